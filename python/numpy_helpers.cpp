// The numpy conversions shared by the bind_*.cpp files (binding.hpp).
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "allmin/model_file/edit_distance.hpp"
#include "allmin/model_file/model_error.hpp"
#include "binding.hpp"

namespace allmin::python {

py::array_t<double> vec3_rows(const std::vector<allmin::Vec3>& rows) {
  py::array_t<double> out({static_cast<py::ssize_t>(rows.size()), py::ssize_t{3}});
  auto view = out.mutable_unchecked<2>();
  for (size_t i = 0; i < rows.size(); ++i)
    for (int k = 0; k < 3; ++k) view(i, k) = rows[i][k];
  return out;
}

py::array_t<double> mat3_stack(const std::vector<allmin::Mat3>& mats) {
  py::array_t<double> out({static_cast<py::ssize_t>(mats.size()), py::ssize_t{3}, py::ssize_t{3}});
  auto view = out.mutable_unchecked<3>();
  for (size_t i = 0; i < mats.size(); ++i)
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) view(i, r, c) = mats[i](r, c);
  return out;
}

int muscle_index(const Model& m, const std::string& name) {
  const int id = m.muscle_id(name);
  if (id < 0) {
    throw py::key_error("no muscle named " + echo(name) + did_you_mean(name, m.muscle_names));
  }
  return id;
}

Eigen::VectorXd vector_arg(const py::array_t<double, py::array::c_style | py::array::forcecast>& a,
                           const char* name, int size, const char* size_name) {
  if (a.ndim() != 1 || a.shape(0) != size) {
    throw py::value_error(std::string(name) + " must be a 1-D array of " + std::to_string(size) +
                          " entries (" + size_name + "), got shape (" +
                          (a.ndim() == 0 ? std::string() : std::to_string(a.shape(0))) +
                          (a.ndim() > 1 ? ", ...)" : ")"));
  }
  Eigen::VectorXd v = Eigen::Map<const Eigen::VectorXd>(a.data(), size);
  for (int i = 0; i < size; ++i) {
    if (!std::isfinite(v[i])) {
      throw py::value_error(std::string(name) + "[" + std::to_string(i) + "] is not finite");
    }
  }
  return v;
}

py::array_t<double> to_numpy(const Eigen::VectorXd& v) {
  py::array_t<double> out(v.size());
  std::copy(v.data(), v.data() + v.size(), out.mutable_data());
  return out;
}

py::array_t<double> to_numpy(const Eigen::MatrixXd& m) {
  py::array_t<double> out({m.rows(), m.cols()});
  auto view = out.mutable_unchecked<2>();
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c) view(r, c) = m(r, c);
  return out;
}

namespace {

std::string shape_string(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k) s += (k ? ", " : "") + std::to_string(a.shape(k));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

}  // namespace

py::ssize_t broadcast_length(std::initializer_list<Broadcast> args, py::ssize_t required,
                             const char* size_name) {
  py::ssize_t n = required;
  const char* first = nullptr;  // the 1-D argument that set n (when required < 0)
  for (const Broadcast& b : args) {
    const bool bad_rank = b.array.ndim() > 1;
    const bool bad_size = b.array.ndim() == 1 && required >= 0 && b.array.shape(0) != required;
    if (bad_rank || bad_size) {
      throw py::value_error(
          std::string(b.name) + " must be a scalar or a 1-D array" +
          (required >= 0 ? " of " + std::to_string(required) + " entries (" + size_name + ")"
                         : std::string()) +
          ", got shape " + shape_string(b.array));
    }
    if (b.array.ndim() == 1 && required < 0) {
      if (!first) {
        n = b.array.shape(0);
        first = b.name;
      } else if (b.array.shape(0) != n) {
        throw py::value_error(std::string(b.name) + " has shape " + shape_string(b.array) +
                              " but " + first + " has shape (" + std::to_string(n) +
                              ",): array arguments must have the same length (or be scalars)");
      }
    }
  }
  if (n < 0) n = 1;
  for (const Broadcast& b : args) {
    if (b.array.ndim() == 0) {
      if (!std::isfinite(b[0])) throw py::value_error(std::string(b.name) + " is not finite");
      continue;
    }
    for (py::ssize_t i = 0; i < b.array.shape(0); ++i) {
      if (!std::isfinite(b[i])) {
        throw py::value_error(std::string(b.name) + "[" + std::to_string(i) + "] is not finite");
      }
    }
  }
  return n;
}

void check_activity(const Broadcast& a, py::ssize_t n) {
  for (py::ssize_t i = 0; i < (a.array.ndim() == 0 ? 1 : n); ++i) {
    if (a[i] < 0 || a[i] > 1) {
      throw py::value_error(std::string(a.name) +
                            (a.array.ndim() == 0 ? std::string() : "[" + std::to_string(i) + "]") +
                            " = " + std::to_string(a[i]) + " is outside [0, 1]");
    }
  }
}

namespace {

std::string shown(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace

void finite_arg(double value, const char* name, bool positive) {
  if (!std::isfinite(value)) {
    throw py::value_error(std::string(name) + " must be finite, got " + shown(value));
  }
  if (positive && !(value > 0)) {
    throw py::value_error(std::string(name) + " must be positive, got " + shown(value));
  }
}

void excitation_arg(double u, const std::string& name) {
  if (!(u >= 0 && u <= 1)) throw py::value_error(name + " must be in [0, 1], got " + shown(u));
}

}  // namespace allmin::python
