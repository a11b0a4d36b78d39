kicktrack_test(test_paper SOURCES unit/paper/test_paper_stages.cpp unit/paper/test_saturation.cpp)
