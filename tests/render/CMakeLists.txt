# Device-tier quality tests on a level built and baked in code: tier selection
# through setupView for every device profile, golden images per API x tier with
# layered tolerances, and measured shadow properties (penumbra widths, static-only
# behaviour, GLES2/GL3 agreement, GL errors, texel snapping, the static-only
# permutation beyond the dynamic shadow distance); and the courtyard sample's
# tiers told apart (made by glim-make-sample and glimcook, printed by glim-tiers).
# Skips where no GL context can be made. Goldens: tests/render/golden/; regenerate
# with GLIM_UPDATE_GOLDENS=1 (golden_test.cpp says how they were made).
glim_add_test(test_render
  image_compare.cpp
  tier_level.cpp
  image_compare_test.cpp
  tier_selection_test.cpp
  golden_test.cpp
  shadow_quality_test.cpp
  cooked_sample.cpp
  tiers_sample_test.cpp
  plan_permutations_test.cpp
  state_cache_test.cpp
  LABELS gl bake FILTER -*Golden*:ImageCompare.*)
# The golden images (and the comparison they use, which needs no GL).
glim_test_group(test_render FILTER *Golden* LABELS golden gl)
glim_test_group(test_render FILTER ImageCompare.* LABELS golden unit)
target_link_libraries(test_render PRIVATE glim_render glim_bake glim_pack glim_report glim_format glim_quality glim_glm
  PkgConfig::OIIO)
# The sample tests run these programs from the same bin/ folder.
add_dependencies(test_render glim-make-sample glimcook glim-tiers)

# render::drawKey and its helpers, no GL.
glim_add_test(test_draw_key draw_key_test.cpp)
target_link_libraries(test_draw_key PRIVATE glim_render)
