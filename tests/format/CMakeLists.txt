# Format tests: round trips, quantisation bounds, corrupted input, atomic writes, packScene.
glim_add_library(glim_format_testkit sample_levels.cpp file_patch.cpp)
target_link_libraries(glim_format_testkit PUBLIC glim_format)

foreach(t roundtrip quantise corrupt write pack)
  if(t STREQUAL corrupt)
    # One case runs glimcook verify on the corrupted files.
    glim_add_test(test_format_${t} ${t}_test.cpp FILTER -FormatCorrupt.GlimcookVerify*)
    glim_test_group(test_format_${t} FILTER FormatCorrupt.GlimcookVerify* LABELS bake)
  else()
    glim_add_test(test_format_${t} ${t}_test.cpp)
  endif()
  target_link_libraries(test_format_${t} PRIVATE glim_format_testkit glim_pack)
endforeach()
