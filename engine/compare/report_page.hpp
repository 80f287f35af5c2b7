// The fixed parts of the report's page: its style and its script (no network, no library).
#pragma once

namespace crystals::compare {

// The <style> body: rows, the side-by-side images, the flip and the slider.
extern const char* const kReportStyle;
// The <script> body. On load it wires each row's flip button and slider and writes what the
// page shows into <html>'s attributes (data-rows, data-failures, data-images,
// data-images-loaded, data-images-broken, data-script-errors, data-state="ready"), which a
// headless browser's DOM dump reads; a script error counts in data-script-errors and shows.
extern const char* const kReportScript;

}  // namespace crystals::compare
