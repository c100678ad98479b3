# Front-end tests: source and diagnostics, lexer, parser, parse errors, and the grammar check,
# which reads grammar/quatcalc.ebnf and the lexer and parser sources from the source tree.
quatcalc_unit_test(test_syntax
  SOURCES test_source.cpp test_lexer.cpp test_parser.cpp test_parse_errors.cpp test_grammar.cpp
  LIBS quatcalc_syntax)
target_compile_definitions(test_syntax PRIVATE QUATCALC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
