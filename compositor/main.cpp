// helio-compositor: the MPI compositing daemon. The receive / reduce / write loop arrives with
// the compositor issue; until then it only answers --help and --version so scripts can find it.
#include <cstdio>
#include <cstring>

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--version")) {
      std::puts("helio-compositor 0.1.0");
      return 0;
    }
  }
  std::fputs("usage: mpirun -n K helio-compositor --listen tcp://127.0.0.1:5700\n"
             "the daemon loop is not built yet in this version\n", stderr);
  return 2;
}
