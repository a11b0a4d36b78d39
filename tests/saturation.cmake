# Tests of the saturation bridge:
# clipped analytic signals against their unclipped truth, edge cases.
kicktrack_test(saturation_tests SOURCES
  unit/saturation/test_saturation_bridge.cpp)
