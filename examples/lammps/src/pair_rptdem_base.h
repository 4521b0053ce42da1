// pair_rptdem_base.h: what rptdem's LAMMPS pair styles share: finite-size spheres in SI
// units, a size neighbour list with per-contact history in a FixNeighHistory of a fixed
// number of doubles, and a cutoff from the largest radius of each type.
#pragma once

#include "pair.h"

#include <exception>
#include <string>
#include <vector>

namespace LAMMPS_NS {
class FixNeighHistory;
}

namespace rptdem_lammps {

class pair_rptdem_base : public LAMMPS_NS::Pair {
 public:
  pair_rptdem_base(LAMMPS_NS::LAMMPS* lmp, const char* style, int history_doubles);
  ~pair_rptdem_base() override;

  void init_style() override;
  void reset_dt() override;
  double atom2cut(int i) override;
  double radii2cut(double r1, double r2) override;

 protected:
  /// Types ranges of a pair_coeff line (arg[0], arg[1]); allocates on first use.
  void type_ranges(int narg, char** arg, int& ilo, int& ihi, int& jlo, int& jhi);
  /// Marks (i, j) for i in [ilo, ihi], j in [max(jlo, i), jhi] as set; calls set(i, j) for
  /// each; stops LAMMPS if none.
  template <class F>
  void for_type_pairs(int ilo, int ihi, int jlo, int jhi, F&& set) {
    int count = 0;
    for (int i = ilo; i <= ihi; i++)
      for (int j = (jlo > i ? jlo : i); j <= jhi; j++, count++) {
        setflag[i][j] = 1;
        set(i, j);
      }
    if (count == 0) error_no_pairs();
  }
  /// A pair_coeff line: the type ranges, then parse(words after them) -> a coefficient set
  /// stored for (i, j) and (j, i) in `table`; a parse error stops LAMMPS with its message.
  template <class Coeff, class Parse>
  void read_coeff(int narg, char** arg, std::vector<Coeff>& table, Parse&& parse) {
    int ilo, ihi, jlo, jhi;
    type_ranges(narg, arg, ilo, ihi, jlo, jhi);
    Coeff c;
    try {
      c = parse(std::vector<std::string>(arg + 2, arg + narg));
    } catch (const std::exception& e) {
      error_coeff(e.what());
    }
    for_type_pairs(ilo, ihi, jlo, jhi, [&](int i, int j) {
      table[pair_index(i, j)] = c;
      table[pair_index(j, i)] = c;
    });
  }
  /// The contact cutoff of types i and j: the sum of their largest radii [m]; stops LAMMPS
  /// if the pair has no coefficients.
  double radius_cutoff(int i, int j);
  /// Index of the type pair (i, j) in a (ntypes + 1)^2 table.
  std::size_t pair_index(int i, int j) const {
    return static_cast<std::size_t>(i * (ntypes_ + 1) + j);
  }
  /// Simulation time at this step [s] (copied into the law's events).
  double step_time() const;
  virtual void allocate_coeffs(std::size_t n) = 0;

  const char* style_;
  double dt_ = 0.0;
  int ntypes_ = 0;
  LAMMPS_NS::FixNeighHistory* fix_history_ = nullptr;

 private:
  void allocate();
  void error_no_pairs();
  void error_coeff(const char* what);
  std::string history_fix_id() const;
  std::string dummy_fix_id() const;

  int history_doubles_;
  std::vector<double> maxrad_;  ///< largest radius per type [m]
};

}  // namespace rptdem_lammps
