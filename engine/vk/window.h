#pragma once
// A GLFW window with a Vulkan swapchain, for real-time playback. Frames are drawn offscreen into a
// RenderTarget (the same passes as headless rendering) and blitted onto the swapchain image.
// Headless code never touches this file; without a display, openWindowSystem() fails cleanly.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "engine/vk/frame_context.h"
#include "engine/vk/window_input.h"

struct GLFWwindow;

namespace btfx::engine {

class Device;
class RenderTarget;

// Initialises GLFW and returns the instance extensions a window surface needs. Throws Failure(Runtime)
// when there is no display (DISPLAY unset, no X server) or no Vulkan support in GLFW.
std::vector<const char*> openWindowSystem();

class Window {
public:
  // `device` must have been created with openWindowSystem()'s extensions.
  Window(const Device& device, int width, int height, const char* title);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  bool shouldClose() const;
  void setTitle(const std::string& title);
  // Processes window events (input, resizes); when the window's size changed, the swapchain follows it.
  // Call once before each frame().
  void poll();
  // The swapchain's size: what a frame is shown at (a caller's target of this size is blitted 1:1).
  VkExtent2D extent() const { return extent_; }
  // The swapchain's format: 8-bit sRGB where the surface offers it. A RenderTarget of this format
  // (RenderTarget::supportsColorFormat) is copied to the screen as it is, without a converting blit.
  VkFormat format() const { return format_; }
  // The colour format a RenderTarget drawn for this window should have: format() where a target can
  // have it, else RenderTarget::kColorFormat (blitted with conversion).
  VkFormat targetFormat() const;
  // Asks for a new client size, as a user's drag of the window's border would, and waits (up to a
  // second) until the window system has applied it; poll() then recreates the swapchain. A window
  // manager may refuse or change the size: extent() says what it became.
  void resize(int width, int height);
  // Input since the last call (events are processed by poll()).
  WindowInput takeInput();
  // One frame: begins a frame of `frames` (which waits only for the frame that last used its slot),
  // lets `record` draw into `target`, blits the result to the swapchain (scaled, where the target's
  // size is not extent()), presents the previous frame and submits this one. A frame is presented by
  // the next frame() call (or a resize, or the window's destruction), once that frame is recorded: on
  // lavapipe presenting waits for the GPU, and the next frame's planning overlaps that wait.
  void frame(FrameContext& frames, RenderTarget& target, const std::function<void(Frame&)>& record);

private:
  void create(int width, int height, const char* title);
  void release();
  void createSwapchain();
  void destroySwapchain();
  void presentPending(); // presents the last frame submitted, if it has not been

  const Device& device_;
  GLFWwindow* window_ = nullptr;
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;
  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  VkExtent2D extent_{};
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  std::vector<VkImage> images_;
  std::vector<VkSemaphore> renderDone_; // one per swapchain image: presentation may still hold the others
  std::vector<VkSemaphore> acquired_;   // one per frame slot: a slot's last wait on it has retired
  WindowInput input_;                   // filled by the GLFW callbacks
  double cursorX_ = 0, cursorY_ = 0;
  std::optional<uint32_t> pending_;    // the swapchain image of the last frame submitted, not yet presented
  bool stale_ = false;                  // a present said the swapchain no longer fits the window
  bool deferPresent_ = true;            // the swapchain has an image to spare for the deferred present
  bool resized_ = false;                // set by the framebuffer-size callback; poll() recreates the swapchain
};

} // namespace btfx::engine
