/* -*- c++ -*- -------------------------------------------------------------
   SPH-GODUNOV: what every pair style of the package shares (not a style
   itself): the hub, the half neighbour list with the hub's cutoff, and one
   parameter per atom type set by pair_coeff I I value and kept in restarts.
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_SPH_BASE_H
#define LMP_PAIR_SPH_BASE_H

#include "pair.h"

namespace LAMMPS_NS {

class FixSPHGodunov;

class PairSPHBase : public Pair {
 public:
  PairSPHBase(class LAMMPS *, const char *style, const char *parameter);
  ~PairSPHBase() override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;

 protected:
  std::string style_;        // the style name, for messages
  std::string parameter_;    // the per-type parameter's name in pair_coeff
  FixSPHGodunov *hub_;
  double *type_parameter_;   // the parameter per atom type

  void allocate();
  /// false when pair_coeff takes no value (the parameter then is 1)
  virtual bool parameter_expected() const { return true; }
  /// stops with an error naming the value when it is out of range
  virtual void check_parameter(double value, const char *text) = 0;
};

}    // namespace LAMMPS_NS

#endif
