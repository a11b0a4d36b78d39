# Tests of the validate module: Tracker import, two views, alignment, agreement.
kicktrack_test(validate_tests
  SOURCES
    unit/validate/test_tracker_reader.cpp
    unit/validate/test_two_views.cpp
    unit/validate/test_agreement.cpp
    unit/validate/test_validate_kick.cpp
    unit/validate/test_pairing.cpp)
