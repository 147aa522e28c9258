// The one Catch2 main of the suite (built once: it dominates compile time).
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
