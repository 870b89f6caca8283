// Nothing lost, nothing mixed: every writer's result is checked and the failing file named with
// the system's reason (a full disk is played by RLIMIT_FSIZE, which needs no privilege: a write
// past the limit fails with EFBIG once SIGXFSZ is ignored), temporaries are removed and the
// previous file kept; temporaries are unique per process and call; the output folder is locked;
// a checkpoint with any flipped bit is refused as corrupt, never read as different data.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "core/error.hpp"
#include "io/hdf5_output.hpp"
#include "io/output_files.hpp"
#include "io/output_lock.hpp"
#include "io/vtk_output.hpp"

namespace cloglb {
namespace {

namespace fs = std::filesystem;

fs::path fresh_folder(const std::string& name) {
  const fs::path d = fs::temp_directory_path() /
                     ("cloglb-safety-" + name + "-" + std::to_string(long(::getpid())));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Files other than `keep` in the folder (leftover temporaries).
int other_files(const fs::path& dir, const std::string& keep) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename() != keep) ++n;
  return n;
}

// Runs `write` with the file-size limit at `bytes` and returns the IoError's message ("" if none).
template <class Write>
std::string error_under_size_limit(rlim_t bytes, Write&& write) {
  std::signal(SIGXFSZ, SIG_IGN);
  rlimit old{};
  getrlimit(RLIMIT_FSIZE, &old);
  rlimit small = old;
  small.rlim_cur = bytes;
  setrlimit(RLIMIT_FSIZE, &small);
  std::string message;
  try {
    write();
  } catch (const IoError& e) {
    message = e.what();
  }
  setrlimit(RLIMIT_FSIZE, &old);
  return message;
}

TEST(OutputSafety, TemporaryNamesAreUniquePerProcessAndCall) {
  const std::string a = io::temporary_path("out/run.h5"), b = io::temporary_path("out/run.h5");
  EXPECT_NE(a, b);
  EXPECT_NE(a.find("." + std::to_string(long(::getpid())) + "-"), std::string::npos) << a;
}

TEST(OutputSafety, FullDiskNamesTheFileKeepsTheOldOneLeavesNoTemporary) {
  const fs::path dir = fresh_folder("csv");
  const std::string path = (dir / "diagnostics.csv").string();
  io::write_atomically(path, [](std::ostream& os) { os << "old\n"; });
  const std::string e = error_under_size_limit(1000, [&] {
    io::write_atomically(path, [](std::ostream& os) { os << std::string(5000, 'x'); });
  });
  EXPECT_EQ(e.rfind("cannot write '" + path + "': File too large", 0), 0u) << e;
  EXPECT_EQ(read_all(path), "old\n");
  EXPECT_EQ(other_files(dir, "diagnostics.csv"), 0);
}

TEST(OutputSafety, VtkWriterFailureIsCaughtThoughWriteReturnsSuccess) {
  const fs::path dir = fresh_folder("vtk");
  lbm::FluidConfig fc;
  fc.cells = {24, 24, 24};
  lbm::Fluid fluid(fc);
  fluid.initialize([](int i, int, int, double& rho, double* u) {
    rho = 1.0 + 1e-3 * i;  // varied data, so compression cannot make the frame tiny
    u[0] = 0.01 * i;
    u[1] = u[2] = 0;
  });
  const Units units(1e-6, 1e-7, 1000);
  const std::string path = (dir / "fluid_0000000001.vti").string();
  const std::string e = error_under_size_limit(4096, [&] {
    io::write_fluid_vti(path, fluid, units, {}, 0.0);
  });
  EXPECT_EQ(e.rfind("cannot write '" + path + "'", 0), 0u) << e;
  EXPECT_FALSE(fs::exists(path));
  EXPECT_EQ(other_files(dir, ""), 0);
  io::write_fluid_vti(path, fluid, units, {}, 0.0);  // without the limit it is written
  EXPECT_GT(fs::file_size(path), 4096u);
}

io::CheckpointData small_checkpoint() {
  io::CheckpointData c;
  c.attrs = {"probe", 2e-6, 1e-7};
  c.step = 1234;
  c.cells = {3, 2, 2};
  for (int i = 0; i < 19 * 12; ++i) c.populations64.push_back(1e-3 * std::sin(0.37 * i + 0.1));
  c.diagnostics.columns = {"step", "time_s"};
  c.diagnostics.units = {"1", "s"};
  c.diagnostics.rows = {{0, 0}, {1234, 1.234e-4}};
  c.state.real["dem/x"] = {1.5e-6, 2.5e-6, 3.5e-6};
  c.state.integer["dem/id"] = {7, 8, 9};
  return c;
}

TEST(OutputSafety, Hdf5FullDiskNamesTheFile) {
  const fs::path dir = fresh_folder("h5");
  const std::string path = (dir / "checkpoint.h5").string();
  const std::string e =
      error_under_size_limit(1500, [&] { io::write_checkpoint(path, small_checkpoint()); });
  EXPECT_EQ(e.rfind("cannot write '" + path + "'", 0), 0u) << e;
  EXPECT_FALSE(fs::exists(path));
  EXPECT_EQ(other_files(dir, ""), 0);
}

bool same(const io::CheckpointData& a, const io::CheckpointData& b) {
  return a.attrs.case_name == b.attrs.case_name && a.attrs.dx_m == b.attrs.dx_m &&
         a.attrs.dt_s == b.attrs.dt_s && a.step == b.step && a.cells == b.cells &&
         a.populations64 == b.populations64 && a.diagnostics.columns == b.diagnostics.columns &&
         a.diagnostics.units == b.diagnostics.units && a.diagnostics.rows == b.diagnostics.rows &&
         a.state.real == b.state.real && a.state.integer == b.state.integer;
}

// Every byte of the file, one bit flipped at a time: the read either refuses the file (exit 5,
// "corrupt checkpoint" once the file opens at all) or returns exactly what was written (the
// flip landed in unused space). The populations' bytes are always detected.
TEST(OutputSafety, CheckpointWithAFlippedBitIsRefused) {
  const fs::path dir = fresh_folder("flip");
  const std::string path = (dir / "checkpoint.h5").string();
  const io::CheckpointData original = small_checkpoint();
  io::write_checkpoint(path, original);
  ASSERT_TRUE(same(io::read_checkpoint(path), original));
  const std::string bytes = read_all(path);
  const std::string payload(reinterpret_cast<const char*>(original.populations64.data()),
                            original.populations64.size() * sizeof(double));
  const std::size_t data_at = bytes.find(payload);
  ASSERT_NE(data_at, std::string::npos);
  const std::string flipped = (dir / "flipped.h5").string();
  int refused = 0, unchanged = 0, corrupt_named = 0;
  for (std::size_t at = 0; at < bytes.size(); ++at) {
    std::string damaged = bytes;
    damaged[at] = char(damaged[at] ^ (1 << (at % 8)));
    std::ofstream(flipped, std::ios::binary | std::ios::trunc) << damaged;
    try {
      const io::CheckpointData read = io::read_checkpoint(flipped);
      ASSERT_TRUE(same(read, original)) << "a flip at byte " << at << " was read as other data";
      ASSERT_FALSE(at >= data_at && at < data_at + payload.size()) << "byte " << at;
      ++unchanged;
    } catch (const IoError& e) {
      ++refused;
      if (std::string(e.what()).find("corrupt checkpoint") != std::string::npos) ++corrupt_named;
    }
  }
  EXPECT_GE(refused, int(payload.size()));
  EXPECT_GT(corrupt_named, int(payload.size()));
  std::printf("%zu bytes: %d flips refused (%d as a corrupt checkpoint), %d in unused space\n",
              bytes.size(), refused, corrupt_named, unchanged);
}

TEST(OutputSafety, OutputFolderIsLockedWhileHeld) {
  const fs::path dir = fresh_folder("lock");
  {
    const io::OutputLock first(dir.string());
    try {
      const io::OutputLock second(dir.string());
      FAIL() << "a second lock on one folder was granted";
    } catch (const IoError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("is in use by another cloglb run (process " + std::to_string(::getpid())),
                std::string::npos)
          << m;
      EXPECT_NE(m.find("--out DIR"), std::string::npos);
    }
  }
  EXPECT_NO_THROW(io::OutputLock again(dir.string()));  // released with its holder
}

}  // namespace
}  // namespace cloglb
