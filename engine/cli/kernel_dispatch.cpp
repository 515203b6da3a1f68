// The launcher's choice of kernel (see kernel_dispatch.hpp).
#include "cli/kernel_dispatch.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "core/isa.hpp"

namespace bedload {

namespace {

// the directory of this executable, where the kernels are built
std::string own_directory() {
  char path[4096];
  const ssize_t n = readlink("/proc/self/exe", path, sizeof path - 1);
  if (n <= 0) return ".";
  path[n] = '\0';
  std::string p(path);
  return p.substr(0, p.find_last_of('/'));
}

}  // namespace

std::optional<int> run_in_kernel(int argc, char** argv) {
#ifdef BEDLOAD_KERNELS
  const char* asked = std::getenv("BEDLOAD_KERNEL");
  std::string kernel;
  if (asked && *asked) {
    kernel = asked;
    if (kernel != "avx512" && kernel != "avx2" && kernel != "baseline") {
      std::fprintf(stderr,
                   "bedload: BEDLOAD_KERNEL = '%s': not a kernel (avx512, avx2 or baseline)\n",
                   asked);
      std::exit(1);
    }
    if (!cpu_runs(kernel.c_str())) {
      std::fprintf(stderr, "bedload: BEDLOAD_KERNEL = %s: this CPU does not run it\n", asked);
      std::exit(1);
    }
  } else {
    kernel = cpu_runs("avx512") ? "avx512" : cpu_runs("avx2") ? "avx2" : "baseline";
  }
  if (kernel == "baseline") return std::nullopt;
  const std::string lib = own_directory() + "/libbedload_kernel_" + kernel + ".so";
  void* handle = dlopen(lib.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    if (asked && *asked) {
      std::fprintf(stderr, "bedload: BEDLOAD_KERNEL = %s: cannot load %s: %s\n", asked, lib.c_str(),
                   dlerror());
      std::exit(1);
    }
    return std::nullopt;  // kernels not beside this binary (a copied executable): the baseline
  }
  using Main = int (*)(int, char**);
  const Main kernel_main = reinterpret_cast<Main>(dlsym(handle, "bedload_main"));
  if (!kernel_main) {
    std::fprintf(stderr, "bedload: %s holds no bedload_main\n", lib.c_str());
    std::exit(1);
  }
  return kernel_main(argc, argv);
#else
  (void)argc, (void)argv;
  if (const char* asked = std::getenv("BEDLOAD_KERNEL");
      asked && *asked && std::strcmp(asked, compiled_isa()) != 0) {
    std::fprintf(
        stderr,
        "bedload: BEDLOAD_KERNEL = %s: this build has only its own kernel (%s; configure with "
        "BEDLOAD_KERNELS=ON and BEDLOAD_NATIVE=OFF)\n",
        asked, compiled_isa());
    std::exit(1);
  }
  return std::nullopt;
#endif
}

}  // namespace bedload
