# The command line: the options table, its parser and help, each value's check, the rules
# between options, --script and --out patterns. The app and the options fuzzer (tests/fuzz) link
# it like any other layer.
crystals_add_layer(cli
  SOURCES
    compare_options.cpp
    crystal_keys.cpp
    option_parser.cpp
    option_rules.cpp
    option_values.cpp
    options.cpp
    output_target.cpp
    progress_option.cpp
    script_keys.cpp
    script_language.cpp
    text_values.cpp
    uniform_option.cpp
    usage_error.cpp
  LAYERS core files glsl vk scene render compare)
