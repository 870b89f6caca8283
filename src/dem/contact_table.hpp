#pragma once
// The contact laws of each pair of particle types, and of each type against the walls, composed
// at run time from sub-models (docs/style.md rule 3): normal (Hertz with viscoelastic damping,
// dem/hertz.hpp), tangential (none, or Mindlin with Coulomb's limit, dem/tangential.hpp) and
// rolling (none, CDT or EPSD, dem/rolling_friction.hpp), each an enum with its parameters, and
// the pair's material constants. A case has one particle type for now: one row.
#include <vector>

#include "core/names.hpp"
#include "dem/material.hpp"

namespace cloglb::dem {

enum class NormalModel { hertz };
enum class TangentialModel { none, mindlin };
// cdt: the study's constant directional torque, bounded so that it never reverses the relative
// rotation within a step (no chatter about rest); cdt_liggghts: the same law taken explicitly as
// LIGGGHTS 3.8 takes it (dem/rolling_friction.hpp).
enum class RollingModel { none, cdt, cdt_liggghts, epsd };
inline constexpr Named<TangentialModel> kTangentialModelNames[] = {
    {TangentialModel::mindlin, "mindlin"}, {TangentialModel::none, "none"}};
inline constexpr Named<RollingModel> kRollingModelNames[] = {
    {RollingModel::cdt, "cdt"},
    {RollingModel::cdt_liggghts, "cdt_liggghts"},
    {RollingModel::epsd, "epsd"},
    {RollingModel::none, "none"}};

struct ContactModel {
  NormalModel normal = NormalModel::hertz;
  TangentialModel tangential = TangentialModel::mindlin;
  RollingModel rolling = RollingModel::cdt;
  double epsd_damping = 0.3;  // EPSD's damping ratio eta_r
  PairConstants constants{};  // Y*, G*, beta, friction, rolling friction of the two materials
  // Whether a contact carries springs from step to step (tangential or EPSD rolling friction).
  bool keeps_springs() const {
    return tangential != TangentialModel::none || rolling == RollingModel::epsd;
  }
};

class ContactTable {
 public:
  ContactTable() = default;
  // Every pair of `types` particle types gets `particle_pair`, every type against the walls
  // `wall_pair`.
  ContactTable(int types, const ContactModel& particle_pair, const ContactModel& wall_pair)
      : types_(types),
        pairs_(std::size_t(types) * std::size_t(types), particle_pair),
        walls_(std::size_t(types), wall_pair) {}
  const ContactModel& pair(int type_i, int type_j) const {
    return pairs_[std::size_t(type_i) * std::size_t(types_) + std::size_t(type_j)];
  }
  const ContactModel& wall(int type) const { return walls_[std::size_t(type)]; }
  int types() const { return types_; }
  bool keeps_springs() const {
    for (const auto& m : pairs_)
      if (m.keeps_springs()) return true;
    for (const auto& m : walls_)
      if (m.keeps_springs()) return true;
    return false;
  }

 private:
  int types_ = 0;
  std::vector<ContactModel> pairs_, walls_;
};

}  // namespace cloglb::dem
