# A consumer of an installed Lucid (CMAKE_PREFIX_PATH names the prefix).
cmake_minimum_required(VERSION 3.22)
project(LucidFindPackageConsumer LANGUAGES CXX)
find_package(Lucid 0.1 CONFIG REQUIRED)
add_executable(consumer ../consumer.cpp)
target_link_libraries(consumer PRIVATE Lucid::lucid)
