kicktrack_test(test_paper SOURCES unit/paper/test_paper_stages.cpp)
