// SPH-GODUNOV: the shared part of the package's pair styles.
// Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.

#include "pair_sph_base.h"


#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neighbor.h"

#include <cstring>
#include <map>

using namespace LAMMPS_NS;

// the columns of a materials file after the name (potentials/README.md)
static const char *const MATERIAL_COLUMNS[] = {"gamma", "c_s", "nu"};
static constexpr int NCOLUMNS = 3;

PairSPHBase::PairSPHBase(LAMMPS *lmp, const char *style, const char *parameter) :
    Pair(lmp), style_(style), parameter_(parameter), hub_(nullptr), type_parameter_(nullptr)
{
  single_enable = 0;
  finitecutflag = 1;    // lists support: neighbour multi may sort atoms by their radius
  restartinfo = 1;
  no_virial_fdotr_compute = 1;
}

PairSPHBase::~PairSPHBase()
{
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(type_parameter_);
  }
}

void PairSPHBase::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) setflag[i][j] = 0;
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  memory->create(type_parameter_, n + 1, "pair:type_parameter");
  for (int i = 0; i <= n; i++) type_parameter_[i] = 0.0;
}

/* ----------------------------------------------------------------------
   pair_coeff I I value: the parameter belongs to an atom type, no mixing
------------------------------------------------------------------------- */

void PairSPHBase::coeff(int narg, char **arg)
{
  if (narg == 3 + atom->ntypes && !utils::is_double(arg[2])) {
    coeff_from_file(arg);
    return;
  }
  const int expected = parameter_expected() ? 3 : 2;
  if (narg != expected)
    error->all(FLERR, "Pair coeff for {} takes {}, got {} arguments", style_,
               expected == 3 ? "I J " + parameter_ : std::string("I J (no ") + parameter_ + ")",
               narg);
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  if (ilo != jlo || ihi != jhi)
    error->all(FLERR, "Pair coeff for {}: {} belongs to an atom type, so I and J must name the "
                      "same types, not {} {}", style_, parameter_, arg[0], arg[1]);
  double value = default_parameter();
  if (expected == 3) {
    value = utils::numeric(FLERR, arg[2], false, lmp);
    check_parameter(value, arg[2]);
  }
  for (int i = ilo; i <= ihi; i++) {
    type_parameter_[i] = value;
    for (int j = i; j <= ihi; j++) setflag[i][j] = 1;
  }
}

/* ----------------------------------------------------------------------
   pair_coeff * * FILE name_1 ... name_N: atom type k is the material name_k
   of the materials file (NULL: a type this style leaves to other styles of
   a hybrid); the style takes its parameter from its column of the file
------------------------------------------------------------------------- */

void PairSPHBase::coeff_from_file(char **arg)
{
  const std::string file = arg[2];
  if (strcmp(arg[0], "*") != 0 || strcmp(arg[1], "*") != 0)
    error->all(FLERR, "Pair coeff for {} with the materials file {} takes * *, not {} {}", style_,
               file, arg[0], arg[1]);
  const char *column = material_column();
  int index = 0;
  while (strcmp(MATERIAL_COLUMNS[index], column) != 0) ++index;

  // rank 0 reads the file (its first line's UNITS must be the run's), every rank parses it
  std::string text;
  if (comm->me == 0) {
    FILE *fp = utils::open_potential(file, lmp, nullptr);
    if (!fp) error->one(FLERR, "Pair coeff for {}: cannot open materials file {}", style_, file);
    char line[1024];
    while (fgets(line, sizeof(line), fp)) text += line;
    fclose(fp);
  }
  int length = text.size();
  MPI_Bcast(&length, 1, MPI_INT, 0, world);
  text.resize(length);
  MPI_Bcast(&text[0], length, MPI_CHAR, 0, world);

  std::map<std::string, std::string> values;    // material -> this style's column
  std::size_t start = 0;
  for (int line_number = 1; start < text.size(); ++line_number) {
    const std::size_t end = text.find('\n', start);
    const auto words = utils::split_words(utils::trim_comment(text.substr(start, end - start)));
    start = end == std::string::npos ? text.size() : end + 1;
    if (words.empty()) continue;
    if (words.size() != NCOLUMNS + 1)
      error->all(FLERR, "Materials file {} line {}: {} words, where name gamma c_s nu are 4",
                 file, line_number, words.size());
    values[words[0]] = words[index + 1];
  }

  if (!allocated) allocate();
  const int ntypes = atom->ntypes;
  for (int i = 1; i <= ntypes; i++) {
    const std::string name = arg[2 + i];
    if (name == "NULL") continue;
    const auto found = values.find(name);
    if (found == values.end())
      error->all(FLERR, "Pair coeff for {}: material {} is not in {}", style_, name, file);
    if (found->second == "-")
      error->all(FLERR, "Pair coeff for {}: {} gives material {} no {}", style_, file, name,
                 column);
    const double value = utils::numeric(FLERR, found->second, false, lmp);
    check_parameter(value, found->second.c_str());
    type_parameter_[i] = value;
  }
  for (int i = 1; i <= ntypes; i++)
    for (int j = i; j <= ntypes; j++)
      setflag[i][j] = strcmp(arg[2 + i], "NULL") != 0 && strcmp(arg[2 + j], "NULL") != 0;
}

void PairSPHBase::init_style()
{
  hub_ = &SPHHub::find_hub(lmp, ("Pair style " + style_).c_str());
  // half list: every pair term is antisymmetric; with lists support the hub trims one from its
  // size-based full list at every build (LAMMPS makes no half list from a size-based full one)
  if (!hub_->support_lists()) neighbor->add_request(this);
  initialised_pairs_.assign((atom->ntypes + 1) * (atom->ntypes + 1), 0);
}

double PairSPHBase::init_one(int i, int j)
{
  initialised_pairs_[i * (atom->ntypes + 1) + j] = 1;
  return hub_->cutoff();
}

/* ----------------------------------------------------------------------
   two types that both have this style's parameter must interact through it;
   in a hybrid, `pair_coeff 1 1 STYLE a` and `pair_coeff 2 2 STYLE b` leave
   the pairs 1-2 to the other sub-styles, and this style would never see them
------------------------------------------------------------------------- */

void PairSPHBase::check_type_pairs() const
{
  const int n = atom->ntypes;
  if (static_cast<int>(initialised_pairs_.size()) != (n + 1) * (n + 1)) return;
  for (int i = 1; i <= n; i++)
    for (int j = i + 1; j <= n; j++)
      if (setflag[i][i] && setflag[j][j] && !initialised_pairs_[i * (n + 1) + j])
        error->all(FLERR, "Pair style {} in pair_style {}: atom types {} and {} both have its {}, "
                   "but no pair_coeff gave it the pairs {} {}, so they would not interact through "
                   "it; give it all its types first (pair_coeff * * {} value, or a materials "
                   "file), then the types that differ", style_, force->pair_style, i, j,
                   parameter_, i, j, style_);
}

/* ---------------------------------------------------------------------- */

void PairSPHBase::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++) {
    fwrite(&setflag[i][i], sizeof(int), 1, fp);
    if (setflag[i][i]) fwrite(&type_parameter_[i], sizeof(double), 1, fp);
  }
}

void PairSPHBase::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; i++) {
    if (me == 0) utils::sfread(FLERR, &setflag[i][i], sizeof(int), 1, fp, nullptr, error);
    MPI_Bcast(&setflag[i][i], 1, MPI_INT, 0, world);
    if (setflag[i][i]) {
      if (me == 0) utils::sfread(FLERR, &type_parameter_[i], sizeof(double), 1, fp, nullptr, error);
      MPI_Bcast(&type_parameter_[i], 1, MPI_DOUBLE, 0, world);
      for (int j = i + 1; j <= atom->ntypes; j++) setflag[i][j] = 1;
    }
  }
}
