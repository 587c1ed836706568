// osvp.Instance, reading and writing every format, and the coverage matrix as CSR arrays.
//
// The CSR triple is scipy's: scipy.sparse.csr_matrix((data, indices, indptr), shape=shape) is
// the coverage matrix A with A[i, j] = 1 when column j covers row i; data is float64 ones,
// indices int32 column numbers (sorted within each row), indptr int64 of length rows + 1.
// Building an instance from CSR arrays sorts each row's indices (scipy allows any order) and then
// validates like every reader (instances/instance.hpp: validate_instance): a duplicate entry, an
// index out of range or a cost below zero is a ValueError naming the problem.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>

#include "instances/base/error.hpp"
#include "instances/formats/instance_io.hpp"
#include "instances/instance.hpp"
#include "python/bindings.hpp"
#include "python/interrupt.hpp"

namespace osvp::python {
namespace {

using Int32Array = py::array_t<std::int32_t, py::array::c_style | py::array::forcecast>;
using Int64Array = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::optional<InstanceFormat> format_argument(const std::optional<std::string>& name) {
  if (!name || name->empty() || *name == "auto") return std::nullopt;
  if (auto f = instance_format_from_name(*name)) return f;
  std::string known;
  for (const auto& n : instance_format_names()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("format '" + *name + "' is not one of auto, " + known);
}

template <class T>
py::array_t<T> to_array(const std::vector<T>& values) {
  py::array_t<T> a(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

py::array_t<double> points_array(const std::vector<Eigen::Vector3d>& points) {
  py::array_t<double> a({static_cast<py::ssize_t>(points.size()), py::ssize_t{3}});
  auto r = a.mutable_unchecked<2>();
  for (std::size_t k = 0; k < points.size(); ++k)
    for (int d = 0; d < 3; ++d) r(static_cast<py::ssize_t>(k), d) = points[k][d];
  return a;
}

std::vector<Eigen::Vector3d> points_from(const DoubleArray& a, const std::string& what) {
  if (a.ndim() != 2 || a.shape(1) != 3) throw InputError(what + " must have shape (n, 3)");
  std::vector<Eigen::Vector3d> points;
  auto r = a.unchecked<2>();
  for (py::ssize_t k = 0; k < a.shape(0); ++k) points.emplace_back(r(k, 0), r(k, 1), r(k, 2));
  return points;
}

py::tuple coverage_csr(const Instance& instance) {
  const CoverageMatrix& m = instance.matrix;
  std::vector<std::int64_t> indptr{0};
  std::vector<std::int32_t> indices;
  indices.reserve(static_cast<std::size_t>(m.num_nonzeros()));
  for (RowIndex i : index_range<RowIndex>(m.num_rows())) {
    for (ColumnIndex j : m.columns_of(i)) indices.push_back(j.value());
    indptr.push_back(static_cast<std::int64_t>(indices.size()));
  }
  py::array_t<double> data(static_cast<py::ssize_t>(indices.size()));
  std::fill(data.mutable_data(), data.mutable_data() + data.size(), 1.0);
  return py::make_tuple(data, to_array(indices), to_array(indptr),
                        py::make_tuple(m.num_rows(), m.num_columns()));
}

// CSR arrays -> rows with sorted column indices; every structural problem is an InputError.
CoverageMatrix matrix_from_csr(const DoubleArray& data, const Int64Array& indices,
                               const Int64Array& indptr,
                               const std::pair<std::int64_t, std::int64_t>& shape) {
  const auto [rows, columns] = shape;
  if (rows < 0 || columns < 0 || rows > INT32_MAX || columns > INT32_MAX)
    throw InputError("shape (" + std::to_string(rows) + ", " + std::to_string(columns) +
                     ") is out of range");
  if (data.ndim() != 1 || indices.ndim() != 1 || indptr.ndim() != 1)
    throw InputError("data, indices and indptr must be one-dimensional");
  if (indptr.size() != rows + 1)
    throw InputError("indptr has " + std::to_string(indptr.size()) +
                     " entries, expected rows + 1 = " + std::to_string(rows + 1));
  if (data.size() != indices.size())
    throw InputError("data has " + std::to_string(data.size()) + " entries but indices has " +
                     std::to_string(indices.size()));
  const std::int64_t* p = indptr.data();
  if (p[0] != 0) throw InputError("indptr[0] must be 0, got " + std::to_string(p[0]));
  if (p[rows] != indices.size())
    throw InputError("indptr[-1] = " + std::to_string(p[rows]) + " but there are " +
                     std::to_string(indices.size()) + " entries");
  std::vector<std::vector<ColumnIndex>> row_lists(static_cast<std::size_t>(rows));
  for (std::int64_t i = 0; i < rows; ++i) {
    if (p[i + 1] < p[i]) throw InputError("indptr decreases at row " + std::to_string(i));
    auto& row = row_lists[static_cast<std::size_t>(i)];
    for (std::int64_t k = p[i]; k < p[i + 1]; ++k) {
      const std::int64_t j = indices.data()[k];
      if (j < 0 || j >= columns)
        throw InputError("row " + std::to_string(i) + ": column " + std::to_string(j) +
                         " is out of range [0, " + std::to_string(columns) + ")");
      if (data.data()[k] != 1.0)
        throw InputError("row " + std::to_string(i) + ", column " + std::to_string(j) +
                         ": coverage entries must be 1 (a 0/1 matrix), got " +
                         std::to_string(data.data()[k]));
      row.emplace_back(static_cast<std::int32_t>(j));
    }
    std::sort(row.begin(), row.end());
  }
  return CoverageMatrix::from_rows(static_cast<std::int32_t>(columns), row_lists);
}

Instance instance_from_csr(const DoubleArray& data, const Int64Array& indices,
                           const Int64Array& indptr,
                           const std::pair<std::int64_t, std::int64_t>& shape,
                           const std::optional<DoubleArray>& cost,
                           const std::optional<Int32Array>& demand, const std::string& name,
                           const std::vector<std::int32_t>& fixed_columns,
                           const std::vector<std::pair<std::int32_t, std::int32_t>>& conflicts,
                           const std::optional<DoubleArray>& view_positions) {
  Instance instance = make_unicost_instance(name, matrix_from_csr(data, indices, indptr, shape));
  if (cost) {
    if (cost->ndim() != 1 || cost->size() != instance.num_columns())
      throw InputError("cost must have one entry per column (" +
                       std::to_string(instance.num_columns()) + ")");
    instance.cost =
        ColumnVector<double>(std::vector<double>(cost->data(), cost->data() + cost->size()));
  }
  if (demand) {
    if (demand->ndim() != 1 || demand->size() != instance.num_rows())
      throw InputError("demand must have one entry per row (" +
                       std::to_string(instance.num_rows()) + ")");
    instance.demand = RowVector<std::int32_t>(
        std::vector<std::int32_t>(demand->data(), demand->data() + demand->size()));
  }
  for (std::int32_t j : fixed_columns) instance.fixed_columns.emplace_back(j);
  for (auto [a, b] : conflicts) instance.conflicts.push_back({ColumnIndex(a), ColumnIndex(b)});
  if (view_positions) instance.view_positions = points_from(*view_positions, "view_positions");
  normalize_and_validate(instance);
  return instance;
}

}  // namespace

void register_instances(py::module_& m) {
  py::class_<Instance>(m, "Instance", R"doc(
A set-covering instance: minimize cost @ x subject to A x >= demand, the fixed columns at 1 and
x_a + x_b <= 1 for every conflict pair, x binary. Rows are the elements to cover (surface voxels),
columns the sets (candidate views). Read one with osvp.read_instance, build one from CSR arrays
with Instance.from_csr. Instances are values: the properties return copies.)doc")
      .def_readonly("name", &Instance::name, "The instance's name (file stem or given name).")
      .def_property_readonly("num_rows", &Instance::num_rows)
      .def_property_readonly("num_columns", &Instance::num_columns)
      .def_property_readonly("num_nonzeros",
                             [](const Instance& i) { return i.matrix.num_nonzeros(); })
      .def_property_readonly(
          "cost", [](const Instance& i) { return to_array(i.cost.raw()); },
          "Column costs (float64, one per column).")
      .def_property_readonly(
          "demand", [](const Instance& i) { return to_array(i.demand.raw()); },
          "Row demands (int32, one per row): how many selected columns each row needs.")
      .def_property_readonly(
          "fixed_columns",
          [](const Instance& i) {
            std::vector<std::int32_t> v;
            for (ColumnIndex c : i.fixed_columns) v.push_back(c.value());
            return v;
          },
          "Columns forced to 1 (sorted).")
      .def_property_readonly(
          "conflicts",
          [](const Instance& i) {
            std::vector<std::pair<std::int32_t, std::int32_t>> v;
            for (const auto& c : i.conflicts) v.emplace_back(c.first.value(), c.second.value());
            return v;
          },
          "Pairs (a, b), a < b, of columns that exclude each other.")
      .def_property_readonly(
          "view_positions", [](const Instance& i) { return points_array(i.view_positions); },
          "Column positions, shape (num_columns, 3), or (0, 3) without geometry.")
      .def_property_readonly(
          "element_positions", [](const Instance& i) { return points_array(i.element_positions); },
          "Row positions, shape (num_rows, 3), or (0, 3) without geometry.")
      .def_property_readonly(
          "provenance", [](const Instance& i) { return i.provenance; },
          "Where the instance came from: (key, value) pairs in order.")
      .def(
          "columns_of",
          [](const Instance& i, std::int32_t row) {
            if (row < 0 || row >= i.num_rows()) throw py::index_error("row out of range");
            std::vector<std::int32_t> v;
            for (ColumnIndex c : i.matrix.columns_of(RowIndex(row))) v.push_back(c.value());
            return v;
          },
          py::arg("row"), "The columns that cover `row`, ascending.")
      .def(
          "rows_of",
          [](const Instance& i, std::int32_t column) {
            if (column < 0 || column >= i.num_columns())
              throw py::index_error("column out of range");
            std::vector<std::int32_t> v;
            for (RowIndex r : i.matrix.rows_of(ColumnIndex(column))) v.push_back(r.value());
            return v;
          },
          py::arg("column"), "The rows that `column` covers, ascending.")
      .def("coverage_csr", &coverage_csr, R"doc(
The coverage matrix as scipy's CSR arrays: (data, indices, indptr, shape), with data float64
ones, indices int32 and indptr int64, so that
scipy.sparse.csr_matrix((data, indices, indptr), shape=shape) is the matrix.)doc")
      .def_static("from_csr", &instance_from_csr, py::arg("data"), py::arg("indices"),
                  py::arg("indptr"), py::arg("shape"), py::kw_only(), py::arg("cost") = py::none(),
                  py::arg("demand") = py::none(), py::arg("name") = "instance",
                  py::arg("fixed_columns") = std::vector<std::int32_t>{},
                  py::arg("conflicts") = std::vector<std::pair<std::int32_t, std::int32_t>>{},
                  py::arg("view_positions") = py::none(), R"doc(
An instance from a 0/1 matrix in CSR arrays (scipy's csr_matrix data, indices, indptr, shape).
Costs default to 1 and demands to 1. Raises ValueError for entries other than 1, an index out of
range, a duplicate entry, inconsistent arrays or any invalid cost, demand or pair.)doc")
      .def("__eq__",
           [](const Instance& a, const Instance& b) {
             return a.name == b.name && a.matrix == b.matrix && a.cost == b.cost &&
                    a.demand == b.demand && a.fixed_columns == b.fixed_columns &&
                    a.conflicts == b.conflicts;
           })
      .def("__repr__", [](const Instance& i) {
        return "<osvp.Instance '" + i.name + "': " + std::to_string(i.num_rows()) + " rows, " +
               std::to_string(i.num_columns()) + " columns, " +
               std::to_string(i.matrix.num_nonzeros()) + " nonzeros>";
      });

  m.def(
      "read_instance",
      [](const std::string& path, const std::optional<std::string>& format) {
        const auto f = format_argument(format);
        return run_interruptible([&](const std::atomic<bool>*) { return read_instance(path, f); });
      },
      py::arg("path"), py::arg("format") = py::none(), R"doc(
Reads an instance: native (.osvp), OR-Library rows ("orlib"), rail, Steiner triples, Matrix
Market ("mtx"). Without a format it is detected as `osvp convert` does (by content, then name).
Raises FileNotFoundError/OSError when the file cannot be read and ValueError (the message names
the file and line) when its content is bad.)doc");
  m.def(
      "write_instance",
      [](const Instance& instance, const std::string& path,
         const std::optional<std::string>& format) {
        const auto f = format_argument(format);
        run_interruptible([&](const std::atomic<bool>*) { write_instance(instance, path, f); });
      },
      py::arg("instance"), py::arg("path"), py::arg("format") = py::none(), R"doc(
Writes an instance atomically (complete or untouched): native, "orlib" rows, free "mps", CPLEX
"lp" or "mtx"; without a format, chosen by the extension (.osvp, .txt, .mps, .lp, .mtx).)doc");
  m.def("instance_formats", &instance_format_names,
        "Names of the instance formats: native, orlib, rail, steiner, mtx, mps, lp.");
}

}  // namespace osvp::python
