#pragma once
// A GLFW window with a Vulkan swapchain, for real-time playback. Frames are drawn offscreen into a
// RenderTarget (the same passes as headless rendering) and blitted onto the swapchain image.
// Headless code never touches this file; without a display, openWindowSystem() fails cleanly.
#include <functional>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "engine/vk/frame_context.h"

struct GLFWwindow;

namespace btfx::engine {

class Device;
class RenderTarget;

// Initialises GLFW and returns the instance extensions a window surface needs. Throws Failure(Runtime)
// when there is no display (DISPLAY unset, no X server) or no Vulkan support in GLFW.
std::vector<const char*> openWindowSystem();

// What the user did since the last takeInput(): cursor movement while a button is held, the wheel, the
// keys pressed (the ones the viewer uses; others are dropped).
enum class Key { Space, Right, Left, C, A, F, S, H, Escape };
struct WindowInput {
  double dx = 0, dy = 0; // cursor movement, pixels
  double scroll = 0;     // wheel steps, up positive
  bool left = false, right = false, shift = false; // buttons and modifier held now
  std::vector<Key> keys;
};

class Window {
public:
  // `device` must have been created with openWindowSystem()'s extensions.
  Window(const Device& device, int width, int height, const char* title);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  bool shouldClose() const;
  void setTitle(const std::string& title);
  // Input since the last call (events are polled by frame()).
  WindowInput takeInput();
  // One frame: polls events, begins a frame of `frames` (which waits only for the frame that last used
  // its slot), lets `record` draw into `target`, blits the result to the swapchain and presents it.
  void frame(FrameContext& frames, RenderTarget& target, const std::function<void(Frame&)>& record);

private:
  void create(int width, int height, const char* title);
  void release();
  void createSwapchain();
  void destroySwapchain();

  const Device& device_;
  GLFWwindow* window_ = nullptr;
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;
  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  VkExtent2D extent_{};
  std::vector<VkImage> images_;
  std::vector<VkSemaphore> renderDone_; // one per swapchain image: presentation may still hold the others
  std::vector<VkSemaphore> acquired_;   // one per frame slot: a slot's last wait on it has retired
  WindowInput input_;                   // filled by the GLFW callbacks
  double cursorX_ = 0, cursorY_ = 0;
};

} // namespace btfx::engine
