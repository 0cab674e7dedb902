// flightsim::sym - fixed-size symbolic matrices and vectors over one graph.
//
// Elements are stored as ExprIds next to one Graph pointer (an Expr handle needs its graph, so it does
// not default-construct the way Eigen scalars must; that is why this is not an Eigen scalar type).
// Every operation is the plain textbook formula: sharing and simplification come from the graph.
#pragma once

#include <array>
#include <initializer_list>
#include <string>

#include "generator/sym/check.h"
#include "generator/sym/expr.h"

namespace flightsim::sym {

template <int R, int C>
class Matrix {
 public:
  static_assert(R > 0 && C > 0, "matrix dimensions must be positive");
  static constexpr int kRows = R;
  static constexpr int kCols = C;

  /// All elements zero.
  explicit Matrix(Graph& graph) : graph_(&graph) { ids_.fill(graph.constant(0.0)); }
  /// Row-major list of exactly R*C elements.
  Matrix(Graph& graph, std::initializer_list<Expr> row_major) : graph_(&graph) {
    FLIGHTSIM_CHECK(row_major.size() == static_cast<std::size_t>(R * C), "Matrix: wrong number of elements");
    int k = 0;
    for (const Expr& e : row_major) {
      if (&e.graph() != graph_) throw Error("Matrix: element from a different graph");
      ids_[static_cast<std::size_t>(k++)] = e.id();
    }
  }

  static Matrix identity(Graph& graph) {
    Matrix m(graph);
    for (int i = 0; i < R && i < C; ++i) m.set(i, i, constant(graph, 1.0));
    return m;
  }

  Graph& graph() const { return *graph_; }
  Expr operator()(int row, int col) const { return {*graph_, ids_[index(row, col)]}; }
  Expr operator[](int i) const {
    static_assert(C == 1, "operator[] is for column vectors");
    return (*this)(i, 0);
  }
  void set(int row, int col, const Expr& value) {
    if (&value.graph() != graph_) throw Error("Matrix::set: element from a different graph");
    ids_[index(row, col)] = value.id();
  }
  void set(int i, const Expr& value) {
    static_assert(C == 1, "set(i, value) is for column vectors");
    set(i, 0, value);
  }

  Matrix<C, R> transpose() const {
    Matrix<C, R> t(*graph_);
    for (int i = 0; i < R; ++i)
      for (int j = 0; j < C; ++j) t.set(j, i, (*this)(i, j));
    return t;
  }
  Matrix<R, 1> column(int col) const {
    Matrix<R, 1> v(*graph_);
    for (int i = 0; i < R; ++i) v.set(i, 0, (*this)(i, col));
    return v;
  }
  /// All elements, row-major.
  const std::array<ExprId, static_cast<std::size_t>(R* C)>& ids() const { return ids_; }

 private:
  static std::size_t index(int row, int col) {
    FLIGHTSIM_CHECK(row >= 0 && row < R && col >= 0 && col < C, "Matrix: index out of range");
    return static_cast<std::size_t>(row * C + col);
  }
  Graph* graph_;
  std::array<ExprId, static_cast<std::size_t>(R* C)> ids_{};
};

template <int N>
using Vector = Matrix<N, 1>;
using Vector3 = Vector<3>;
using Matrix3 = Matrix<3, 3>;

/// The symbols prefix1..prefixN as a vector.
template <int N>
Vector<N> symbol_vector(Graph& graph, const std::string& prefix) {
  Vector<N> v(graph);
  for (int i = 0; i < N; ++i) v.set(i, symbol(graph, prefix + std::to_string(i + 1)));
  return v;
}

template <int R, int C>
Matrix<R, C> operator+(const Matrix<R, C>& a, const Matrix<R, C>& b) {
  Matrix<R, C> out(a.graph());
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j) out.set(i, j, a(i, j) + b(i, j));
  return out;
}

template <int R, int C>
Matrix<R, C> operator-(const Matrix<R, C>& a, const Matrix<R, C>& b) {
  Matrix<R, C> out(a.graph());
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j) out.set(i, j, a(i, j) - b(i, j));
  return out;
}

template <int R, int C>
Matrix<R, C> operator-(const Matrix<R, C>& a) {
  Matrix<R, C> out(a.graph());
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j) out.set(i, j, -a(i, j));
  return out;
}

template <int R, int C>
Matrix<R, C> operator*(const Expr& s, const Matrix<R, C>& a) {
  Matrix<R, C> out(a.graph());
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j) out.set(i, j, s * a(i, j));
  return out;
}

template <int R, int K, int C>
Matrix<R, C> operator*(const Matrix<R, K>& a, const Matrix<K, C>& b) {
  Matrix<R, C> out(a.graph());
  for (int i = 0; i < R; ++i) {
    for (int j = 0; j < C; ++j) {
      Expr sum = a(i, 0) * b(0, j);
      for (int k = 1; k < K; ++k) sum = sum + a(i, k) * b(k, j);
      out.set(i, j, sum);
    }
  }
  return out;
}

template <int N>
Expr dot(const Vector<N>& a, const Vector<N>& b) {
  Expr sum = a[0] * b[0];
  for (int i = 1; i < N; ++i) sum = sum + a[i] * b[i];
  return sum;
}

template <int N>
Expr squared_norm(const Vector<N>& a) {
  Expr sum = square(a[0]);
  for (int i = 1; i < N; ++i) sum = sum + square(a[i]);
  return sum;
}

template <int N>
Expr norm(const Vector<N>& a) {
  return sqrt(squared_norm(a));
}

inline Vector3 cross(const Vector3& a, const Vector3& b) {
  return Vector3(a.graph(), {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]});
}

/// The vector v of a skew-symmetric matrix [v]x (reads the lower triangle).
inline Vector3 vee(const Matrix3& m) { return Vector3(m.graph(), {m(2, 1), m(0, 2), m(1, 0)}); }

}  // namespace flightsim::sym
