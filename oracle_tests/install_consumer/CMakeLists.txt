# Another implementation's test suite as it would use gsm: find_package, link gsm::reference, check a result.
cmake_minimum_required(VERSION 3.25)
project(gsm_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(gsm 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE gsm::reference)
