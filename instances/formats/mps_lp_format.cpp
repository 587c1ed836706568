#include "instances/formats/mps_lp_format.hpp"

#include <string>
#include <vector>

#include "instances/base/number_format.hpp"

namespace osvp {
namespace {

std::string var(ColumnIndex j) {
  return "x" + std::to_string(j.value());
}

std::string model_name(const Instance& instance) {
  std::string name = instance.name.empty() ? "osvp" : instance.name;
  for (char& c : name)
    if (c == ' ' || c == '\t') c = '_';
  return name;
}

// Conflict rows of each column, for the column-wise MPS section.
std::vector<std::vector<std::size_t>> conflicts_by_column(const Instance& instance) {
  std::vector<std::vector<std::size_t>> by_column(static_cast<std::size_t>(instance.num_columns()));
  for (std::size_t e = 0; e < instance.conflicts.size(); ++e) {
    by_column[static_cast<std::size_t>(instance.conflicts[e].first.value())].push_back(e);
    by_column[static_cast<std::size_t>(instance.conflicts[e].second.value())].push_back(e);
  }
  return by_column;
}

}  // namespace

void write_free_mps(const Instance& instance, std::ostream& out) {
  out << "* osvp set-covering model " << model_name(instance) << ": " << instance.num_rows()
      << " coverage rows, " << instance.conflicts.size() << " conflict rows, "
      << instance.fixed_columns.size() << " fixed columns\n";
  // "FREE" after the name makes COIN-OR's reader use free format; glpsol --freemps ignores it.
  out << "NAME " << model_name(instance) << " FREE\n";
  out << "ROWS\n N obj\n";
  for (RowIndex i : index_range<RowIndex>(instance.num_rows())) out << " G r" << i.value() << '\n';
  for (std::size_t e = 0; e < instance.conflicts.size(); ++e) out << " L k" << e << '\n';
  out << "COLUMNS\n";
  out << " MARKER 'MARKER' 'INTORG'\n";
  const auto conflict_rows = conflicts_by_column(instance);
  for (ColumnIndex j : index_range<ColumnIndex>(instance.num_columns())) {
    out << ' ' << var(j) << " obj " << format_double(instance.cost[j]) << '\n';
    for (RowIndex i : instance.matrix.rows_of(j))
      out << ' ' << var(j) << " r" << i.value() << " 1\n";
    for (std::size_t e : conflict_rows[static_cast<std::size_t>(j.value())])
      out << ' ' << var(j) << " k" << e << " 1\n";
  }
  out << " MARKER 'MARKER' 'INTEND'\n";
  out << "RHS\n";
  for (RowIndex i : index_range<RowIndex>(instance.num_rows()))
    if (instance.demand[i] != 0) out << " rhs r" << i.value() << ' ' << instance.demand[i] << '\n';
  for (std::size_t e = 0; e < instance.conflicts.size(); ++e) out << " rhs k" << e << " 1\n";
  out << "BOUNDS\n";
  for (ColumnIndex j : index_range<ColumnIndex>(instance.num_columns())) {
    if (instance.is_fixed(j)) {
      out << " FX bnd " << var(j) << " 1\n";
    } else {
      out << " LO bnd " << var(j) << " 0\n UP bnd " << var(j) << " 1\n";
    }
  }
  out << "ENDATA\n";
}

void write_cplex_lp(const Instance& instance, std::ostream& out) {
  constexpr int kTermsPerLine = 8;  // LP readers limit line length
  out << "\\ osvp set-covering model " << model_name(instance) << '\n';
  out << "Minimize\n obj:";
  int terms = 0;
  for (ColumnIndex j : index_range<ColumnIndex>(instance.num_columns())) {
    if (terms > 0 && terms % kTermsPerLine == 0) out << "\n     ";
    out << (terms > 0 ? " + " : " ") << format_double(instance.cost[j]) << ' ' << var(j);
    ++terms;
  }
  if (terms == 0) out << " 0";
  out << "\nSubject To\n";
  for (RowIndex i : index_range<RowIndex>(instance.num_rows())) {
    out << " r" << i.value() << ':';
    int k = 0;
    for (ColumnIndex j : instance.matrix.columns_of(i)) {
      if (k > 0 && k % kTermsPerLine == 0) out << "\n    ";
      out << (k > 0 ? " + " : " ") << var(j);
      ++k;
    }
    if (k == 0) out << " 0 x0";
    out << " >= " << instance.demand[i] << '\n';
  }
  for (std::size_t e = 0; e < instance.conflicts.size(); ++e)
    out << " k" << e << ": " << var(instance.conflicts[e].first) << " + "
        << var(instance.conflicts[e].second) << " <= 1\n";
  out << "Bounds\n";
  for (ColumnIndex j : index_range<ColumnIndex>(instance.num_columns())) {
    if (instance.is_fixed(j)) {
      out << ' ' << var(j) << " = 1\n";
    } else {
      out << " 0 <= " << var(j) << " <= 1\n";
    }
  }
  out << "Generals\n";
  for (ColumnIndex j : index_range<ColumnIndex>(instance.num_columns())) {
    out << ' ' << var(j);
    if ((j.value() + 1) % 16 == 0 || j.value() + 1 == instance.num_columns()) out << '\n';
  }
  out << "End\n";
}

}  // namespace osvp
