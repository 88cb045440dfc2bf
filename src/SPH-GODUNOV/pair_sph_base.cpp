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

PairSPHBase::PairSPHBase(LAMMPS *lmp, const char *style) :
    Pair(lmp), style_(style), hub_(nullptr)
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
  type_parameters_.assign(MAX_PARAMETERS * (n + 1), 0.0);
}

std::string PairSPHBase::parameter_list() const
{
  std::string list;
  for (const std::string &name : parameter_names()) list += (list.empty() ? "" : " ") + name;
  return list;
}

std::vector<double> PairSPHBase::default_parameters() const
{
  return std::vector<double>(material_columns().size(), 0.0);
}

void PairSPHBase::set_type_parameters(int i, const double *values)
{
  for (std::size_t k = 0; k < material_columns().size(); k++)
    type_parameters_[MAX_PARAMETERS * i + k] = values[k];
}

void PairSPHBase::clear_type_parameters()
{
  if (!allocated) return;
  std::fill(type_parameters_.begin(), type_parameters_.end(), 0.0);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) setflag[i][j] = 0;
}

/* ----------------------------------------------------------------------
   pair_coeff I I values: the parameters belong to an atom type, no mixing
------------------------------------------------------------------------- */

void PairSPHBase::coeff(int narg, char **arg)
{
  if (narg == 3 + atom->ntypes && !utils::is_double(arg[2])) {
    coeff_from_file(arg);
    return;
  }
  const std::vector<std::string> names = parameter_names();
  const int expected = 2 + static_cast<int>(names.size());
  if (narg != expected)
    error->all(FLERR, "Pair coeff for {} takes {}, got {} arguments", style_,
               names.empty() ? std::string("I J alone")
                             : "I J " + parameter_list(),
               narg);
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  if (ilo != jlo || ihi != jhi)
    error->all(FLERR, "Pair coeff for {}: {} belongs to an atom type, so I and J must name the "
               "same types, not {} {}", style_, names.empty() ? "the law" : parameter_list(),
               arg[0], arg[1]);
  std::vector<double> values = default_parameters();
  for (std::size_t k = 0; k < names.size(); k++) {
    values[k] = utils::numeric(FLERR, arg[2 + k], false, lmp);
    check_parameter(k, values[k], arg[2 + k]);
  }
  for (int i = ilo; i <= ihi; i++) {
    set_type_parameters(i, values.data());
    for (int j = i; j <= ihi; j++) setflag[i][j] = 1;
  }
}

/* ----------------------------------------------------------------------
   pair_coeff * * FILE name_1 ... name_N: atom type k is the material name_k
   of the materials file (NULL: a type this style leaves to other styles of
   a hybrid); the style takes its parameters from their columns, which the
   file's first line after the comments names
------------------------------------------------------------------------- */

void PairSPHBase::coeff_from_file(char **arg)
{
  const std::string file = arg[2];
  if (strcmp(arg[0], "*") != 0 || strcmp(arg[1], "*") != 0)
    error->all(FLERR, "Pair coeff for {} with the materials file {} takes * *, not {} {}", style_,
               file, arg[0], arg[1]);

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

  const std::vector<std::string> columns = material_columns();
  std::vector<std::string> header;                             // name and the column names
  std::map<std::string, std::vector<std::string>> materials;    // name -> this style's columns
  std::vector<std::size_t> where;                               // this style's columns in a line
  std::size_t start = 0;
  for (int line_number = 1; start < text.size(); ++line_number) {
    const std::size_t end = text.find('\n', start);
    const auto words = utils::split_words(utils::trim_comment(text.substr(start, end - start)));
    start = end == std::string::npos ? text.size() : end + 1;
    if (words.empty()) continue;
    if (header.empty()) {
      if (words[0] != "name")
        error->all(FLERR, "Materials file {} line {}: the first line after the comments names "
                   "the columns (name gamma c_s ...), not {}", file, line_number, words[0]);
      header = words;
      for (const std::string &column : columns) {
        const auto found = std::find(header.begin(), header.end(), column);
        if (found == header.end())
          error->all(FLERR, "Pair coeff for {}: materials file {} has no column {}", style_,
                     file, column);
        where.push_back(found - header.begin());
      }
      continue;
    }
    if (words.size() != header.size())
      error->all(FLERR, "Materials file {} line {}: {} words, where its columns ({}) are {}",
                 file, line_number, words.size(), utils::join_words(header, " "), header.size());
    auto &values = materials[words[0]];
    for (std::size_t k : where) values.push_back(words[k]);
  }

  if (!allocated) allocate();
  const int ntypes = atom->ntypes;
  std::vector<double> values = default_parameters();
  values.resize(columns.size());
  for (int i = 1; i <= ntypes; i++) {
    const std::string name = arg[2 + i];
    if (name == "NULL") continue;
    const auto found = materials.find(name);
    if (found == materials.end())
      error->all(FLERR, "Pair coeff for {}: material {} is not in {}", style_, name, file);
    for (std::size_t k = 0; k < columns.size(); k++) {
      const std::string &text_k = found->second[k];
      if (text_k == "-")
        error->all(FLERR, "Pair coeff for {}: {} gives material {} no {}", style_, file, name,
                   columns[k]);
      values[k] = utils::numeric(FLERR, text_k, false, lmp);
      check_parameter(k, values[k], text_k.c_str());
    }
    set_type_parameters(i, values.data());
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
                   parameter_list().empty() ? "law" : parameter_list(), i, j, style_);
}

/* ---------------------------------------------------------------------- */

void PairSPHBase::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++) {
    fwrite(&setflag[i][i], sizeof(int), 1, fp);
    if (setflag[i][i]) fwrite(&type_parameters_[MAX_PARAMETERS * i], sizeof(double), MAX_PARAMETERS, fp);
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
      double *row = &type_parameters_[MAX_PARAMETERS * i];
      if (me == 0) utils::sfread(FLERR, row, sizeof(double), MAX_PARAMETERS, fp, nullptr, error);
      MPI_Bcast(row, MAX_PARAMETERS, MPI_DOUBLE, 0, world);
      for (int j = i + 1; j <= atom->ntypes; j++) setflag[i][j] = 1;
    }
  }
}
