#include "engine/vk/window_input.h"

#include <array>
#include <utility>

namespace btfx::engine {
namespace {

constexpr std::array<std::pair<Key, std::string_view>, 11> kNames{{{Key::Space, "space"},
                                                                  {Key::Right, "right"},
                                                                  {Key::Left, "left"},
                                                                  {Key::C, "c"},
                                                                  {Key::A, "a"},
                                                                  {Key::F, "f"},
                                                                  {Key::M, "m"},
                                                                  {Key::P, "p"},
                                                                  {Key::S, "s"},
                                                                  {Key::H, "h"},
                                                                  {Key::Escape, "escape"}}};

} // namespace

std::string_view keyName(Key key) {
  for (const auto& [k, name] : kNames)
    if (k == key) return name;
  return "?";
}

std::optional<Key> keyFromName(std::string_view name) {
  for (const auto& [k, n] : kNames)
    if (n == name) return k;
  return std::nullopt;
}

std::string_view keyNames() { return "space, right, left, c, a, f, m, p, s, h, escape"; }

} // namespace btfx::engine
