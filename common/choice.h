#pragma once
// Named choices ("fuzzy", "kalman", "vision", ...) as enums. Each enum has one
// name table, specialised beside the enum; every parser (CLI, YAML, JSON records)
// goes through ParseChoice, so the allowed values and the message live in one place.

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sb {

/// Specialise per enum: `static constexpr std::array<std::pair<E, const char*>, N> kNames`.
template <typename E>
struct ChoiceTable;

/// The name of a value ("?" for a value outside the table).
template <typename E>
constexpr const char* ChoiceName(E e) {
  for (const auto& [v, n] : ChoiceTable<E>::kNames) {
    if (v == e) return n;
  }
  return "?";
}

/// Every name, in table order.
template <typename E>
std::vector<std::string> ChoiceNames() {
  std::vector<std::string> out;
  for (const auto& [v, n] : ChoiceTable<E>::kNames) out.emplace_back(n);
  return out;
}

/// "a | b | c": the allowed names, for help texts and messages.
template <typename E>
std::string ChoiceList() {
  std::string out;
  for (const auto& [v, n] : ChoiceTable<E>::kNames)
    out += (out.empty() ? "" : " | ") + std::string(n);
  return out;
}

/// The value named `text`, or nullopt.
template <typename E>
std::optional<E> TryParseChoice(std::string_view text) {
  for (const auto& [v, n] : ChoiceTable<E>::kNames) {
    if (text == n) return v;
  }
  return std::nullopt;
}

/// The value named `text`; throws std::invalid_argument "field: 'text' is not a | b".
template <typename E>
E ParseChoice(std::string_view text, std::string_view field) {
  if (const std::optional<E> v = TryParseChoice<E>(text)) return *v;
  throw std::invalid_argument(std::string(field) + ": '" + std::string(text) + "' is not " +
                              ChoiceList<E>());
}

}  // namespace sb
