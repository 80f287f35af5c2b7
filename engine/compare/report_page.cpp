#include "compare/report_page.hpp"

namespace crystals::compare {

const char* const kReportStyle = R"(
body { font: 14px/1.4 sans-serif; margin: 1em; background: #f4f4f4; color: #222; }
header p { margin: 0.2em 0; }
.pair { background: #fff; border-left: 6px solid #2a2; margin: 1em 0; padding: 0.5em 1em; }
.pair.differs, .pair.missing { border-left-color: #d22; }
.verdict { font-weight: bold; margin-right: 0.5em; }
.differs .verdict, .missing .verdict { color: #d22; }
.match .verdict { color: #2a2; }
.views { display: flex; flex-wrap: wrap; gap: 1em; align-items: flex-start; }
figure { margin: 0; }
figcaption { font-size: 12px; color: #555; }
img { display: block; image-rendering: pixelated; }
.stack { position: relative; display: inline-block; }
.stack .over { position: absolute; top: 0; left: 0; height: 100%; overflow: hidden;
               border-right: 1px solid #f0f; }
.stack .over img { max-width: none; }
table.fields { border-collapse: collapse; font-size: 12px; }
table.fields td, table.fields th { border: 1px solid #ccc; padding: 1px 6px; text-align: left; }
#script-error { color: #d22; font-weight: bold; }
)";

const char* const kReportScript = R"(
(function () {
  var root = document.documentElement;
  var errors = 0;
  window.addEventListener('error', function (e) {
    errors += 1;
    root.setAttribute('data-script-errors', String(errors));
    var box = document.getElementById('script-error');
    if (box) box.textContent = 'script error: ' + (e.message || e);
  });
  function wire(row) {
    var flip = row.querySelector('.flip');
    if (flip) {
      flip.querySelector('button').addEventListener('click', function () {
        var img = flip.querySelector('img');
        var showing = img.getAttribute('data-showing') === 'actual' ? 'expected' : 'actual';
        img.src = img.getAttribute('data-' + showing);
        img.setAttribute('data-showing', showing);
        flip.querySelector('.showing').textContent = showing;
      });
    }
    var slide = row.querySelector('.slide');
    if (slide) {
      var range = slide.querySelector('input');
      var over = slide.querySelector('.over');
      var set = function () { over.style.width = range.value + '%'; };
      range.addEventListener('input', set);
      set();
    }
  }
  window.addEventListener('load', function () {
    var rows = document.querySelectorAll('.pair');
    for (var i = 0; i < rows.length; i++) wire(rows[i]);
    var images = document.querySelectorAll('img');
    var loaded = 0, broken = 0;
    for (var j = 0; j < images.length; j++) {
      if (images[j].complete && images[j].naturalWidth > 0) loaded += 1; else broken += 1;
    }
    root.setAttribute('data-rows', String(rows.length));
    root.setAttribute('data-failures',
                      String(document.querySelectorAll('.pair.differs, .pair.missing').length));
    root.setAttribute('data-images', String(images.length));
    root.setAttribute('data-images-loaded', String(loaded));
    root.setAttribute('data-images-broken', String(broken));
    root.setAttribute('data-script-errors', String(errors));
    root.setAttribute('data-state', 'ready');
  });
})();
)";

}  // namespace crystals::compare
