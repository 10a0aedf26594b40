// Writes the paper's U-turn knots (tests/fixtures/uturn.hpp) as a CSV for the CLI tests:
//   uturn_knots_csv OUT.csv [uturn|bend108]
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <string>

#include "tests/fixtures/uturn.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: uturn_knots_csv OUT.csv [uturn|bend108]\n");
    return 2;
  }
  const std::string shape = argc > 2 ? argv[2] : "uturn";
  const auto knots = shape == "bend108" ? inlane::fixtures::bend108_knots() : inlane::fixtures::uturn_knots();
  std::ofstream out(argv[1]);
  out << "id,x,y,note\n" << std::setprecision(12);  // extra columns must be ignored
  for (std::size_t i = 0; i < knots.size(); ++i) out << i << ',' << knots[i].x << ',' << knots[i].y << ",paper\n";
  return out ? 0 : 1;
}
