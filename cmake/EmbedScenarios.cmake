# Writes OUT (a C++ include) holding each XML file of FILES as a raw string literal in kBuiltinTable.
# Run in script mode: cmake -DOUT=... -DFILES="a.xml|b.xml" -P EmbedScenarios.cmake
set(body "// Generated from scenarios/xml by cmake/EmbedScenarios.cmake; do not edit.\n")
string(APPEND body "struct BuiltinEntry { const char* name; const char* xml; };\n")
string(APPEND body "static const BuiltinEntry kBuiltinTable[] = {\n")
string(REPLACE "|" ";" FILES "${FILES}")
foreach(f IN LISTS FILES)
  get_filename_component(name "${f}" NAME_WE)
  file(READ "${f}" text)
  string(APPEND body "  {\"${name}\", R\"icetank_xml(${text})icetank_xml\"},\n")
endforeach()
string(APPEND body "};\n")
file(WRITE "${OUT}.tmp" "${body}")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different "${OUT}.tmp" "${OUT}")
