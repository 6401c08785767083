// The Catch2 main for every core test executable (Catch2 3 brings its own).
#ifndef QUATKIT_CATCH3
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
#endif
