// SPDX-License-Identifier: GPL-3.0-or-later
#include "nscd/Materials.hpp"

#include "nscd/Core.hpp"

#include <cmath>
#include <string>

namespace nscd {

int MaterialTable::add(double density) {
  if (!(density > 0.0) || !std::isfinite(density))
    throw InputError("material " + std::to_string(size()) + ": density must be positive and finite, got " +
                     std::to_string(density));
  const int oldSize = size();
  const int newSize = oldSize + 1;
  std::vector<ContactLaw> laws(newSize * newSize);
  std::vector<char> set(newSize * newSize, 0);
  for (int a = 0; a < oldSize; ++a)
    for (int b = 0; b < oldSize; ++b) {
      laws[a * newSize + b] = laws_[a * oldSize + b];
      set[a * newSize + b] = lawSet_[a * oldSize + b];
    }
  laws_.swap(laws);
  lawSet_.swap(set);
  density_.push_back(density);
  return oldSize;
}

void MaterialTable::checkId(int id, const char* role) const {
  if (!valid(id))
    throw InputError(std::string(role) + ": unknown material id " + std::to_string(id) + " (" +
                     std::to_string(size()) + " materials defined)");
}

void MaterialTable::setContactLaw(int a, int b, double friction, double restitution) {
  checkId(a, "contact law");
  checkId(b, "contact law");
  if (!(friction >= 0.0) || !std::isfinite(friction))
    throw InputError("contact law (" + std::to_string(a) + "," + std::to_string(b) +
                     "): friction must be finite and >= 0, got " + std::to_string(friction));
  if (!(restitution >= 0.0 && restitution <= 1.0))
    throw InputError("contact law (" + std::to_string(a) + "," + std::to_string(b) +
                     "): restitution must lie in [0, 1], got " + std::to_string(restitution));
  const int n = size();
  laws_[a * n + b] = laws_[b * n + a] = ContactLaw{friction, restitution};
  lawSet_[a * n + b] = lawSet_[b * n + a] = 1;
}

double MaterialTable::density(int id) const {
  checkId(id, "density");
  return density_[id];
}

bool MaterialTable::hasContactLaw(int a, int b) const {
  return valid(a) && valid(b) && lawSet_[a * size() + b];
}

const ContactLaw& MaterialTable::contactLaw(int a, int b) const {
  if (!hasContactLaw(a, b))
    throw InputError("no contact law set between materials " + std::to_string(a) + " and " + std::to_string(b));
  return laws_[a * size() + b];
}

}  // namespace nscd
