// The subcommands of the `toricut` CLI. Each gets the arguments after its own
// name (argv[0] is the first argument, not the program) and returns the exit
// code: 0 success, 1 bad input (one line "toricut: <file>: <message>" on
// stderr), 2 usage error.
#pragma once

namespace toricut {

int runInfo(int argc, char** argv);       // info_cmd.cpp
int runGenerate(int argc, char** argv);   // generate_cmd.cpp
int runDecompose(int argc, char** argv);  // decompose_cmd.cpp
int runBench(int argc, char** argv);      // bench_cmd.cpp

}  // namespace toricut
