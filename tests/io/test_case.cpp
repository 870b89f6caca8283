// The strict case reader: a valid case parses into SI values; errors carry file:line:column,
// key and the valid range; --set overrides apply before validation.
#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"
#include "io/case.hpp"

namespace cloglb {
namespace {

const std::string kCase = R"(
[case]
name = "t"
[fluid]
density = 998.2
dynamic_viscosity = "1.002 mPa*s"
body_force_density = ["1 Pa/m", 0, 0]
[domain]
cells = [8, 4, 2]
dx = "2 um"
[boundaries]
x_min = "periodic"
x_max = "periodic"
y_min = "wall"
y_max = "wall"
z_min = "periodic"
z_max = "periodic"
[lbm]
collision = "mrt"
dt = "1 us"
[lbm.mrt]
bulk_rate = 1.0
[run]
end_time = "0.1 ms"
)";

TEST(Case, ParsesValuesToSi) {
  const io::Case c = io::parse_case(kCase, "t.toml");
  EXPECT_EQ(c.name, "t");
  EXPECT_NEAR(c.fluid.kinematic_viscosity, 1.002e-3 / 998.2, 1e-15);
  EXPECT_EQ(c.fluid.body_force_density[0], 1.0);
  EXPECT_EQ(c.domain.cells[0], 8);
  EXPECT_NEAR(c.domain.dx, 2e-6, 1e-20);
  EXPECT_EQ(c.domain.faces[2], lbm::FaceKind::wall);
  EXPECT_EQ(c.lbm.collision.model, lbm::CollisionModel::mrt);
  EXPECT_EQ(c.lbm.collision.mrt.bulk, 1.0);
  EXPECT_FALSE(c.lbm.tau_given);
  EXPECT_NEAR(c.lbm.dt, 1e-6, 1e-20);
  EXPECT_NEAR(c.run.end_time, 1e-4, 1e-18);
  EXPECT_EQ(c.output.directory, "out/t");
}

std::string error_of(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    io::parse_case(text, "t.toml", sets);
  } catch (const CaseError& e) {
    return e.what();
  }
  return "";
}

TEST(Case, ErrorsNameFileLineKeyAndValidRange) {
  std::string bad = kCase;
  bad.replace(bad.find("cells = [8, 4, 2]"), 17, "cells = [8, -4, 2]");
  EXPECT_EQ(
      error_of(bad),
      "t.toml:9:9: key 'domain.cells': component 1 = -4 is out of range. Valid: [nx, ny, nz], "
      "integers in [1, 1048576]");
}

TEST(Case, OverridesApplyAndAreNamedInErrors) {
  const io::Case c =
      io::parse_case(kCase, "t.toml", {"domain.cells=[16, 8, 4]", "lbm.collision=mrt"});
  EXPECT_EQ(c.domain.cells[0], 16);
  EXPECT_EQ(io::origin(c, "domain.cells"), "--set domain.cells=[16, 8, 4]");
  // MRT rates with a non-MRT collision are inconsistent
  EXPECT_NE(
      error_of(kCase, {"lbm.collision=trt"}).find("MRT rates given but lbm.collision is \"trt\""),
      std::string::npos);
  EXPECT_EQ(
      error_of(kCase, {"domain.dx=-1"}).rfind("--set domain.dx=-1: key 'domain.dx': value -1", 0),
      0u);
}

// lbm.streaming picks the sweep (the two-array pull by default, or in place by the AA pattern,
// which runs TRT and BGK only).
TEST(Case, StreamingChoosesTheSweepAndRefusesAaWithMrt) {
  EXPECT_EQ(io::parse_case(kCase, "t.toml").lbm.streaming, lbm::SweepKernel::vector);
  const std::string e = error_of(kCase, {"lbm.streaming=aa"});
  EXPECT_NE(e.find("key 'lbm.streaming'"), std::string::npos) << e;
  EXPECT_NE(e.find("not MRT"), std::string::npos) << e;
  EXPECT_NE(error_of(kCase, {"lbm.streaming=pull"}).find("two_arrays"), std::string::npos);
}

TEST(Case, RejectsBothViscosities) {
  std::string bad = kCase;
  bad.replace(bad.find("density = 998.2"), 15, "density = 998.2\nkinematic_viscosity = 1e-6");
  EXPECT_NE(error_of(bad).find("both kinematic_viscosity and dynamic_viscosity"),
            std::string::npos);
}

// A quoted key with a dot is one key of that literal name, not the path it spells: it used to
// pass as known (its path was) and be ignored.
TEST(Case, QuotedDottedKeysAreRefusedNotIgnored) {
  const std::string e = error_of("\"lbm.magic\" = 5" + kCase);
  EXPECT_NE(e.find("key \"lbm.magic\": a quoted key with '.'"), std::string::npos) << e;
  EXPECT_EQ(e.rfind("t.toml:1:", 0), 0u) << e;
  std::string in_section = kCase;
  in_section.replace(in_section.find("bulk_rate = 1.0"), 15, "bulk_rate = 1.0\n\"a.b\" = 1");
  EXPECT_NE(error_of(in_section).find("key \"a.b\" in [lbm.mrt]"), std::string::npos);
}

// --set key[i]=value replaces one element of an array the case holds (it used to be stored as a
// key named "key[i]" and silently ignored); a bad index or a non-array is refused.
TEST(Case, IndexedOverridesReplaceOneElement) {
  const io::Case c = io::parse_case(kCase, "t.toml", {"domain.cells[1]=6"});
  EXPECT_EQ(c.domain.cells[0], 8);
  EXPECT_EQ(c.domain.cells[1], 6);
  EXPECT_EQ(c.domain.cells[2], 2);
  EXPECT_NE(error_of(kCase, {"domain.cells[3]=6"})
                .find("domain.cells has 3 elements; valid indices 0 to 2"),
            std::string::npos);
  EXPECT_NE(error_of(kCase, {"domain.dx[0]=1"}).find("domain.dx is not an array in the case file"),
            std::string::npos);
  EXPECT_NE(error_of(kCase, {"domain.cells[x]=1"}).find("'[x]' is not an index"),
            std::string::npos);
  EXPECT_NE(error_of(kCase, {"domain.cells[1]=-6"}).find("component 1 = -6 is out of range"),
            std::string::npos);
}

}  // namespace
}  // namespace cloglb
