// A program outside the project that uses the installed gap8sim library (tests/install_check.cmake).
#include "sim/soc/gap8_soc.hpp"
#include <cstdio>
int main(int argc, char** argv) {
  gap8::soc::Gap8Soc soc({});
  soc.load(argv[1]);
  auto r = soc.run(1'000'000'000);
  std::printf("exit %u after %llu FC cycles\n", r.exit_status, (unsigned long long)r.fc_cycles);
}
