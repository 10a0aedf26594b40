# The CLI's own contract: --version and --help answer, unknown subcommands fail.
add_test(NAME cli_version COMMAND inlane --version)
set_tests_properties(cli_version PROPERTIES LABELS "unit;cli" PASS_REGULAR_EXPRESSION "^inlane [0-9]+\\.[0-9]+\\.[0-9]+")
add_test(NAME cli_help COMMAND inlane --help)
set_tests_properties(cli_help PROPERTIES LABELS "unit;cli" PASS_REGULAR_EXPRESSION "smooth.*plan.*sim.*suite")
add_test(NAME cli_unknown_subcommand COMMAND inlane frobnicate)
set_tests_properties(cli_unknown_subcommand PROPERTIES LABELS "unit;cli" WILL_FAIL TRUE)
