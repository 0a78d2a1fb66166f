// kinelab: the host program. Everything is in kinelab_host; see cli.cpp.
#include "kinelab/host/cli.hpp"

int main(int argc, char** argv) { return kinelab::host::run_cli(argc, argv); }
