# runtime/quality: tier rules on synthetic caps, device profile parsing and
# clamping, the ESM exponent's precision bound; one test on real contexts
# (skipped where none can be made).
glim_add_test(test_quality
  tier_test.cpp
  profile_test.cpp
  clamp_test.cpp
  esm_test.cpp
  real_caps_test.cpp
  FILTER -RealCaps.*)
glim_test_group(test_quality FILTER RealCaps.* LABELS gl)
target_link_libraries(test_quality PRIVATE glim_quality glim_math)
