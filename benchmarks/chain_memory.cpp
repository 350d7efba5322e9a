// Peak resident memory of an N-link chain (model/chain_model.hpp) set up and
// stepped with the endpoint scheme: one process per N, so that the peak is
// that chain's alone. Prints "links unknowns steps peak_rss_kB".
//   build/benchmarks/chain_memory 10000 [steps]

#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>

#include "hamilton/hamilton_scheme.hpp"
#include "model/chain_model.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: chain_memory LINKS [STEPS]\n");
    return 2;
  }
  const int links = std::atoi(argv[1]);
  const int steps = argc > 2 ? std::atoi(argv[2]) : 3;
  if (links < 1 || steps < 0) {
    std::fprintf(stderr, "chain_memory: LINKS must be >= 1 and STEPS >= 0\n");
    return 2;
  }
  const hamilton::Model model = hamilton::make_chain_model(links);
  hamilton::HamiltonScheme scheme(model.system, {});
  scheme.initialize(model.initial.state);
  for (int k = 0; k < steps; ++k)
    if (!scheme.advance(model.simulation.dt).ok()) {
      std::fprintf(stderr, "chain_memory: step %d failed\n", k + 1);
      return 1;
    }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf("%d %d %d %ld\n", links, scheme.unknown_count(), steps, usage.ru_maxrss);
  return 0;
}
