#include "bounded_read.hpp"

#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <sstream>
#include <thread>

#include "input_error.hpp"

namespace kolsky {

BoundedResult run_bounded(const std::function<bool()>& work, double seconds) {
  std::fflush(nullptr);  // nothing buffered is written twice
  const pid_t child = fork();
  if (child < 0) return work() ? BoundedResult::ok : BoundedResult::failed;  // no process to spare: read in place
  if (child == 0) _exit(work() ? 0 : 1);
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  for (int status = 0;;) {
    const pid_t r = waitpid(child, &status, WNOHANG);
    if (r == child) return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? BoundedResult::ok : BoundedResult::failed;
    if (r < 0) return BoundedResult::failed;
    if (std::chrono::steady_clock::now() >= until) {
      kill(child, SIGKILL);
      waitpid(child, &status, 0);
      return BoundedResult::timed_out;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

namespace {

herr_t visit_attribute(hid_t, const char*, const H5A_info_t*, void*) { return 0; }

herr_t visit_object(hid_t file, const char* name, const H5O_info_t*, void*) {
  // Every attribute header of every object (what the readers look at first: /meta, /summary).
  return H5Aiterate_by_name(file, name, H5_INDEX_NAME, H5_ITER_INC, nullptr, visit_attribute, nullptr, H5P_DEFAULT) < 0 ? -1 : 0;
}

bool read_structure(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY | H5F_ACC_SWMR_READ, H5P_DEFAULT);
  if (f < 0) f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return false;
  const bool ok = H5Ovisit2(f, H5_INDEX_NAME, H5_ITER_INC, visit_object, nullptr, H5O_INFO_BASIC) >= 0;
  return H5Fclose(f) >= 0 && ok;
}

}  // namespace

void require_readable_run_file(const std::string& path, double seconds) {
  switch (run_bounded([&] { return read_structure(path); }, seconds)) {
    case BoundedResult::ok: return;
    case BoundedResult::failed:
      throw InputError(path + ": cannot be read as a kolsky run file (HDF5): not one, or damaged (a run killed while it "
                              "was created, or two runs writing it at once); run that case again");
    case BoundedResult::timed_out: {
      std::ostringstream m;
      m << path << ": damaged: reading its structure did not finish within " << seconds
        << " s (HDF5 loops on a file that two runs wrote at once); run that case again";
      throw InputError(m.str());
    }
  }
}

}  // namespace kolsky
