// flightsim::codegen - building the arguments of a FunctionSpec from symbolic matrices: inputs unpacked
// under their symbols' names, outputs, call results and reading an argument back as a matrix.
#pragma once

#include <string>
#include <vector>

#include "generator/codegen/function_spec.h"
#include "generator/sym/matrix.h"

namespace flightsim::codegen {

/// The elements of `m`, row-major.
template <int R, int C>
std::vector<sym::ExprId> ids_of(const sym::Matrix<R, C>& m) {
  return {m.ids().begin(), m.ids().end()};
}

/// The names of the symbol nodes `symbols`.
std::vector<std::string> names_of(const sym::Graph& g, const std::vector<sym::ExprId>& symbols);

/// N fresh symbols name1..nameN (throws if a name is taken: a result must not alias an input).
std::vector<sym::ExprId> fresh_symbols(sym::Graph& g, const std::string& name, int n);

/// Input argument whose elements are the given symbols, unpacked under the symbols' names.
template <int N>
Argument input(const std::string& name, const sym::Vector<N>& symbols, const std::string& doc,
               const std::string& units) {
  const std::vector<sym::ExprId> ids = ids_of(symbols);
  return eigen_argument(name, N, 1, ids, doc, units, names_of(symbols.graph(), ids));
}

template <int R, int C>
Argument output(const std::string& name, const sym::Matrix<R, C>& values, const std::string& doc,
                const std::string& units) {
  return eigen_argument(name, R, C, ids_of(values), doc, units);
}

/// A single value returned as T (not Vec<T, 1>).
inline Argument scalar_output(const std::string& name, const sym::Expr& value, const std::string& doc,
                              const std::string& units) {
  return scalar_argument(name, value.id(), doc, units);
}

/// A call's result: R x C fresh symbols element_prefix1.., held in the caller's local `name` and
/// unpacked under the symbols' names where the caller reads them.
template <int R, int C = 1>
Argument call_result(sym::Graph& g, const std::string& name, const std::string& element_prefix) {
  const std::vector<sym::ExprId> ids = fresh_symbols(g, element_prefix, R * C);
  return eigen_argument(name, R, C, ids, "", "", names_of(g, ids));
}

/// The elements of an R x C argument (row-major) as a matrix, e.g. a call's result in the caller.
template <int R, int C = 1>
sym::Matrix<R, C> matrix_of(sym::Graph& g, const Argument& argument) {
  FLIGHTSIM_CHECK(argument.elements.size() == static_cast<std::size_t>(R * C), "matrix_of: shape mismatch");
  sym::Matrix<R, C> m(g);
  for (int i = 0; i < R; ++i)
    for (int k = 0; k < C; ++k) m.set(i, k, sym::Expr(g, argument.elements[static_cast<std::size_t>(C * i + k)]));
  return m;
}

template <int N>
sym::Vector<N> vector_of(sym::Graph& g, const Argument& argument) {
  return matrix_of<N, 1>(g, argument);
}

}  // namespace flightsim::codegen
