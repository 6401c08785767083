# Must fail: 0.x releases are compatible only within the same minor version.
cmake_minimum_required(VERSION 3.16)
project(quatkit_version_mismatch LANGUAGES CXX)
find_package(quatkit 0.2 CONFIG REQUIRED)
