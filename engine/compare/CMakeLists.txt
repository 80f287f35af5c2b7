# Pictures judged: the one image comparison and its tolerance (the golden tests' and
# `crystals --compare`'s), heat maps, the pairs of two folders, and the report.
crystals_add_layer(compare
  SOURCES
    heat_map.cpp
    image_compare.cpp
    pairs.cpp
    png_file.cpp
    report_data.cpp
    report_html.cpp
    report_page.cpp
    report_text.cpp
  LAYERS core files io)
