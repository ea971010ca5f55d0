# Writes the first ```cpp block of DOC that begins with the line "// example: runtime" to OUT, so
# the documentation's example is compiled and run as a test (tests/CMakeLists.txt).
file(READ "${DOC}" text)
string(FIND "${text}" "```cpp\n// example: runtime" at)
if(at LESS 0)
  message(FATAL_ERROR "${DOC} has no ```cpp block starting with // example: runtime")
endif()
math(EXPR at "${at} + 7")
string(SUBSTRING "${text}" ${at} -1 rest)
string(FIND "${rest}" "```" end)
string(SUBSTRING "${rest}" 0 ${end} code)
file(WRITE "${OUT}.new" "${code}")
file(COPY_FILE "${OUT}.new" "${OUT}" ONLY_IF_DIFFERENT)
