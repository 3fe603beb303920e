# Skin: LUT properties, hand fit vs its quoted numbers (docs/skin.md), automatic fit, GLSL op counts, mesh curvature.
glim_add_test(test_skin_lut skin_lut_test.cpp FILTER -SkinLutCli.*)
glim_test_group(test_skin_lut FILTER SkinLutCli.* LABELS bake)
target_link_libraries(test_skin_lut PRIVATE glim_skin PkgConfig::OIIO)
add_dependencies(test_skin_lut glim-skin-lut)  # the CLI test runs it

glim_add_test(test_skin_fit skin_fit_test.cpp)
target_link_libraries(test_skin_fit PRIVATE glim_skin)
if(GLSLANG_VALIDATOR)
  target_compile_definitions(test_skin_fit PRIVATE GLIM_GLSLANG_VALIDATOR="${GLSLANG_VALIDATOR}")
endif()

glim_add_test(test_skin_curvature skin_curvature_test.cpp)
target_link_libraries(test_skin_curvature PRIVATE glim_skin glim_import)

# The committed runtime shader shaders_gles2/skin_fit.glsl equals the cooker's output.
glim_add_test(test_skin_runtime_glsl skin_runtime_glsl_test.cpp)
target_link_libraries(test_skin_runtime_glsl PRIVATE glim_skin)
