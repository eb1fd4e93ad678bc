// SPDX-License-Identifier: GPL-3.0-or-later
// Materials (density) and per-pair contact laws (Coulomb friction, Newton restitution).
#pragma once

#include <vector>

namespace nscd {

struct ContactLaw {
  double friction = 0.0;     // Coulomb coefficient mu >= 0
  double restitution = 0.0;  // Newton coefficient e in [0, 1]
};

// Materials are numbered 0, 1, ... in the order they are added. Walls have a
// material too (its density is unused). A contact law must be set explicitly
// for every pair of materials that can touch: there is no silent default.
class MaterialTable {
 public:
  int add(double density);  // throws InputError unless density > 0 and finite
  void setContactLaw(int a, int b, double friction, double restitution);

  int size() const { return static_cast<int>(density_.size()); }
  bool valid(int id) const { return id >= 0 && id < size(); }
  double density(int id) const;
  bool hasContactLaw(int a, int b) const;
  const ContactLaw& contactLaw(int a, int b) const;  // throws InputError if unset

 private:
  std::vector<double> density_;
  std::vector<ContactLaw> laws_;  // size() x size(), symmetric
  std::vector<char> lawSet_;
  void checkId(int id, const char* role) const;
};

}  // namespace nscd
