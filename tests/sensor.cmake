# Tests of the sensor module: saturation detection on constructed recordings.
kicktrack_test(sensor_tests SOURCES unit/sensor/test_saturation.cpp)
