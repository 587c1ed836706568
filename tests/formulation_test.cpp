// Formulations: row selection (demand 0, filters), alpha, start view, beta, provenance, and the
// identity on OR-Library instances.
#include <gtest/gtest.h>

#include "formulations/distance_constraints.hpp"
#include "formulations/formulation.hpp"
#include "instances/base/error.hpp"
#include "instances/formats/instance_io.hpp"
#include "tests/test_support.hpp"

namespace osvp {
namespace {

using testing::cols;

// A raw visibility-like instance: 6 voxels, 4 views on a square (side 2) at height 1.
//   row 0: views {0,1,2,3}   row 1: {0,1}   row 2: {} demand 0 (seen by nobody)
//   row 3: {2}               row 4: {1,2,3} row 5: {0,3} demand 0 (not asked for)
Instance raw_instance() {
  Instance in = make_unicost_instance(
      "raw", CoverageMatrix::from_rows(4, {cols({0, 1, 2, 3}), cols({0, 1}), cols({}), cols({2}),
                                           cols({1, 2, 3}), cols({0, 3})}));
  in.demand[RowIndex(2)] = 0;
  in.demand[RowIndex(5)] = 0;
  in.view_positions = {{1, 1, 1}, {-1, 1, 1}, {-1, -1, 1}, {1, -1, 1}};
  for (int i = 0; i < 6; ++i) in.element_positions.emplace_back(i, 0, 0);
  in.provenance = {{"source", "hand-made"}};
  normalize_and_validate(in);
  return in;
}

std::string formulation_error(const Instance& raw, const FormulationOptions& options) {
  try {
    formulate(raw, options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::vector<std::int32_t> kept(const FormulatedModel& f) {
  std::vector<std::int32_t> out;
  for (RowIndex i : f.kept_rows) out.push_back(i.value());
  return out;
}

TEST(Formulation, DefaultsDropOnlyRowsWithoutDemand) {
  const FormulatedModel f = formulate(raw_instance(), {});
  EXPECT_EQ(kept(f), (std::vector<std::int32_t>{0, 1, 3, 4}));
  EXPECT_EQ(f.model.demand, (RowVector<std::int32_t>{1, 1, 1, 1}));
  EXPECT_EQ(f.model.matrix.row_size(RowIndex(3)), 3);
  // Element positions follow their rows, view geometry is kept whole.
  EXPECT_EQ(f.model.element_positions[2], Eigen::Vector3d(3, 0, 0));
  EXPECT_EQ(f.model.view_positions.size(), 4u);
  EXPECT_TRUE(f.model.fixed_columns.empty());
  EXPECT_TRUE(f.model.conflicts.empty());
  EXPECT_EQ(f.model.provenance_value("source"), "hand-made");
  EXPECT_EQ(f.model.provenance_value("formulation.alpha"), "file");
  EXPECT_EQ(f.model.provenance_value("formulation.row_filter"), "none");
  EXPECT_EQ(f.model.provenance_value("formulation.kept_rows"), "0-1,3-4");
  EXPECT_EQ(f.model.provenance_value("formulation.raw_rows"), "6");
}

TEST(Formulation, AlphaAboveRowLengthIsAnExplainedError) {
  FormulationOptions o;
  o.alpha = 2;
  EXPECT_EQ(formulation_error(raw_instance(), o),
            "instance raw: alpha 2 exceeds the number of columns that cover 1 kept rows (e.g. row "
            "3, covered by 1), so the model would be infeasible; use the 'stated' row filter "
            "(--filter stated) to drop rows covered by fewer than alpha columns");
}

TEST(Formulation, StatedFilterDropsRowsSeenByFewerThanAlpha) {
  FormulationOptions o;
  o.alpha = 3;
  o.row_filter = RowFilter::kStated;
  const FormulatedModel f = formulate(raw_instance(), o);
  EXPECT_EQ(kept(f), (std::vector<std::int32_t>{0, 4}));
  EXPECT_EQ(f.model.demand, (RowVector<std::int32_t>{3, 3}));
  EXPECT_EQ(f.model.provenance_value("formulation.alpha"), "3");
  EXPECT_EQ(f.model.provenance_value("formulation.row_filter"), "stated");
}

TEST(Formulation, PaperFilterKeepsRowsSeenByMoreThanThreshold) {
  FormulationOptions o;
  o.row_filter = RowFilter::kPaperCompatible;
  o.filter_threshold = 2;
  const FormulatedModel f = formulate(raw_instance(), o);
  EXPECT_EQ(kept(f), (std::vector<std::int32_t>{0, 4}));  // lengths 4 and 3 > 2
  EXPECT_EQ(f.model.provenance_value("formulation.filter_threshold"), "2");
  o.filter_threshold = 3;
  EXPECT_EQ(kept(formulate(raw_instance(), o)), (std::vector<std::int32_t>{0}));
  // The paper's defaults on a real scale: threshold 20 on scp41 keeps the rows with > 20 columns.
  const Instance scp41 = read_instance(testing::data_path("benchmarks/orlib/scp41.txt"));
  FormulationOptions paper;
  paper.row_filter = RowFilter::kPaperCompatible;
  const FormulatedModel g = formulate(scp41, paper);
  std::int32_t expected = 0;
  for (RowIndex i : index_range<RowIndex>(scp41.num_rows()))
    expected += scp41.matrix.row_size(i) > 20;
  EXPECT_EQ(g.model.num_rows(), expected);
  EXPECT_GT(expected, 0);
  EXPECT_LT(expected, scp41.num_rows());
}

TEST(Formulation, StartViewByIndexOrNearestPosition) {
  FormulationOptions o;
  o.start_view = ColumnIndex(2);
  FormulatedModel f = formulate(raw_instance(), o);
  EXPECT_EQ(f.model.fixed_columns, cols({2}));
  EXPECT_EQ(f.model.provenance_value("formulation.start_view"), "2");
  FormulationOptions p;
  p.initial_position = Eigen::Vector3d(-0.9, -1.2, 3);
  EXPECT_EQ(formulate(raw_instance(), p).start_view, ColumnIndex(2));
  p.initial_position = Eigen::Vector3d(0, 1, 1);  // equidistant from views 0 and 1: lower index
  f = formulate(raw_instance(), p);
  EXPECT_EQ(f.start_view, ColumnIndex(0));
  EXPECT_EQ(f.model.fixed_columns, cols({0}));
  EXPECT_EQ(f.model.provenance_value("formulation.initial_position"), "0 1 1");
}

TEST(Formulation, BetaAddsTheProtocolsDistanceConflicts) {
  Instance raw = raw_instance();
  raw.conflicts.push_back({ColumnIndex(0), ColumnIndex(2)});  // the raw instance's own conflict
  normalize_and_validate(raw);
  FormulationOptions o;
  o.beta = 1.0;  // square of side 2: the four sides (d = 2 = d_min), not the diagonals
  const FormulatedModel f = formulate(raw, o);
  const std::vector<ConflictPair> expected = {{ColumnIndex(0), ColumnIndex(1)},
                                              {ColumnIndex(0), ColumnIndex(2)},
                                              {ColumnIndex(0), ColumnIndex(3)},
                                              {ColumnIndex(1), ColumnIndex(2)},
                                              {ColumnIndex(2), ColumnIndex(3)}};
  EXPECT_EQ(f.model.conflicts, expected);
  EXPECT_EQ(f.model.provenance_value("formulation.beta"), "1");
  o.beta = std::sqrt(2.0);  // the diagonals join
  EXPECT_EQ(formulate(raw, o).model.conflicts.size(), 6u);
  EXPECT_EQ(distance_conflicts(raw.view_positions, std::sqrt(2.0)).size(), 6u);
}

TEST(Formulation, ParametersThatDoNotApplyAreRejected) {
  const Instance raw = raw_instance();
  const Instance orlib = read_instance(testing::data_path("benchmarks/orlib/scp41.txt"));
  FormulationOptions beta;
  beta.beta = 2;
  EXPECT_EQ(formulation_error(orlib, beta),
            "instance scp41: beta 2 needs view positions, and this instance has none");
  FormulationOptions position;
  position.initial_position = Eigen::Vector3d(0, 0, 1);
  EXPECT_NE(formulation_error(orlib, position).find("needs view positions"), std::string::npos);
  FormulationOptions both;
  both.start_view = ColumnIndex(0);
  both.initial_position = Eigen::Vector3d(0, 0, 1);
  EXPECT_NE(formulation_error(raw, both).find("not both"), std::string::npos);
  FormulationOptions range;
  range.start_view = ColumnIndex(4);
  EXPECT_EQ(formulation_error(raw, range), "instance raw: start view 4 is out of range [0, 4)");
  FormulationOptions alpha;
  alpha.alpha = 0;
  EXPECT_NE(formulation_error(raw, alpha).find("alpha must be at least 1"), std::string::npos);
  FormulationOptions negative;
  negative.beta = -1;
  EXPECT_NE(formulation_error(raw, negative).find("beta must be"), std::string::npos);
}

TEST(Formulation, OrLibraryInstancesFormulateToThemselvesAndTakeAStartByIndex) {
  const Instance raw = read_instance(testing::data_path("benchmarks/orlib/scp41.txt"));
  const FormulatedModel f = formulate(raw, {});
  EXPECT_EQ(f.model.matrix, raw.matrix);
  EXPECT_EQ(f.model.cost, raw.cost);
  EXPECT_EQ(f.model.demand, raw.demand);
  EXPECT_EQ(f.kept_rows.size(), 200u);
  FormulationOptions o;
  o.alpha = 2;
  o.start_view = ColumnIndex(7);
  const FormulatedModel g = formulate(raw, o);
  EXPECT_EQ(g.model.fixed_columns, cols({7}));
  for (std::int32_t d : g.model.demand) EXPECT_EQ(d, 2);
}

TEST(Formulation, IndexRanges) {
  EXPECT_EQ(format_index_ranges({}), "");
  EXPECT_EQ(format_index_ranges({3}), "3");
  EXPECT_EQ(format_index_ranges({0, 1, 2, 5, 7, 8}), "0-2,5,7-8");
}

}  // namespace
}  // namespace osvp
