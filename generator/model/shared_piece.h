// flightsim::model - a model piece that several catalog rows use, derived on first use only.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <utility>

namespace flightsim::model {

/// The value of `derive`, computed the first time it is read and then reused. Copies share one
/// value, so each row's builder can hold its own copy. Deriving a piece no selected row reads (the
/// equations of motion for a solver of leg_lengths alone) would cost generation time and nothing else.
template <class T>
class SharedPiece {
 public:
  explicit SharedPiece(std::function<T()> derive) : state_(std::make_shared<State>(std::move(derive))) {}

  /// Const like a value read; the one-time derivation is not an observable change.
  const T& operator*() const {
    if (!state_->value) state_->value.emplace(state_->derive());
    return *state_->value;
  }
  const T* operator->() const { return &**this; }

 private:
  struct State {
    explicit State(std::function<T()> d) : derive(std::move(d)) {}
    std::function<T()> derive;
    std::optional<T> value;
  };
  std::shared_ptr<State> state_;
};

}  // namespace flightsim::model
