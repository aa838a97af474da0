add_library(povtrace_lexer STATIC
  source.cpp
  diagnostic.cpp
  keyword.cpp
  token.cpp
  lexer.cpp
  decimal_fast_path.cpp
)
target_include_directories(povtrace_lexer PUBLIC ${PROJECT_SOURCE_DIR})
