# quatkit_readme_example(<name> <output file>): writes the ```cpp block of
# README.md between `<!-- example: <name> -->` and `<!-- end example -->` to
# <output file>, so the README cannot drift from what compiles; re-run at
# configure time whenever the README changes.
function(quatkit_readme_example name output)
  set(readme "${PROJECT_SOURCE_DIR}/README.md")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${readme}")
  file(READ "${readme}" readme_text)
  string(REGEX MATCH "<!-- example: ${name} -->[ \t\r\n]*```cpp\n([^`]*)\n```\n<!-- end example -->" _ "${readme_text}")
  if(NOT CMAKE_MATCH_1)
    message(FATAL_ERROR "README.md has no block between <!-- example: ${name} --> and <!-- end example -->")
  endif()
  file(CONFIGURE OUTPUT "${output}" CONTENT "${CMAKE_MATCH_1}\n" @ONLY)
endfunction()
