// inlane's programs load the reference BLAS and LAPACK (libblas3, liblapack3) by their
// DT_RPATH, whichever libblas.so.3 the system's alternatives select (CMakeLists.txt):
// with OpenBLAS, Ipopt's MUMPS rounded differently with the heap layout, and fleet runs
// changed with the number of planning threads.
#include <gtest/gtest.h>
#include <link.h>

#include <climits>
#include <cstdlib>
#include <string>
#include <vector>

#include "planner/solvers/ipopt_solver.hpp"

namespace {

std::vector<std::string> loaded_objects() {
  std::vector<std::string> names;
  dl_iterate_phdr(
      [](dl_phdr_info* info, size_t, void* data) {
        static_cast<std::vector<std::string>*>(data)->emplace_back(info->dlpi_name ? info->dlpi_name : "");
        return 0;
      },
      &names);
  return names;
}

// The file behind the loaded object whose name ends in soname ("" if none is loaded).
std::string loaded_file(const std::string& soname) {
  for (const auto& name : loaded_objects()) {
    if (name.size() < soname.size() || name.compare(name.size() - soname.size(), soname.size(), soname) != 0)
      continue;
    char real[PATH_MAX];
    return realpath(name.c_str(), real) ? std::string(real) : name;
  }
  return "";
}

}  // namespace

TEST(ReferenceBlas, IpoptRunsOnTheReferenceBlasAndLapack) {
  // Keeps libipopt (and with it MUMPS, BLAS, LAPACK) among this program's libraries.
  volatile auto solve = &inlane::solve_ipopt;
  ASSERT_NE(solve, nullptr);
  const std::string blas = loaded_file("/libblas.so.3");
  const std::string lapack = loaded_file("/liblapack.so.3");
  ASSERT_FALSE(blas.empty()) << "no libblas.so.3 loaded";
  ASSERT_FALSE(lapack.empty()) << "no liblapack.so.3 loaded";
  EXPECT_NE(blas.find("/blas/libblas.so.3"), std::string::npos) << "BLAS loaded from " << blas;
  EXPECT_NE(lapack.find("/lapack/liblapack.so.3"), std::string::npos) << "LAPACK loaded from " << lapack;
}
