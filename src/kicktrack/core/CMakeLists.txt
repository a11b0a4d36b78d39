kicktrack_module(core SOURCES error.cpp require.cpp)
