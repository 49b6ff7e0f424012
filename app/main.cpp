// The `uavplan` executable: everything lives in run_cli (app/cli.cpp) so tests can call it.
#include <iostream>

#include "app/cli.hpp"

int main(int argc, char** argv) { return uavplan::app::run_cli(argc, argv, std::cout, std::cerr); }
