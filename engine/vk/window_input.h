#pragma once
// What a user does to a viewer between two frames: mouse movement with buttons held, the wheel and the
// keys the viewer knows. The window (window.h) fills it from GLFW; a scripted run (scene/view_script.h)
// fills the same struct, so both go through the viewer's one input handler.
#include <optional>
#include <string_view>
#include <vector>

namespace btfx::engine {

// The keys the viewer uses; others are dropped.
enum class Key { Space, Right, Left, C, A, F, M, P, S, H, Escape };

// The key's name as a script writes it ("space", "right", "left", "c", "a", "f", "m", "p", "s", "h", "escape").
std::string_view keyName(Key key);
// The key a name gives, or nullopt for a name that is none of keyName()'s.
std::optional<Key> keyFromName(std::string_view name);
// Every key name, comma separated: for error messages.
std::string_view keyNames();

struct WindowInput {
  double dx = 0, dy = 0; // cursor movement while a button is held, pixels
  double scroll = 0;     // wheel steps, up positive
  bool left = false, right = false, shift = false; // buttons and modifier held now
  std::vector<Key> keys;
};

} // namespace btfx::engine
