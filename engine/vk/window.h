#pragma once
// A GLFW window with a Vulkan swapchain, for real-time playback. Frames are drawn offscreen into a
// RenderTarget (the same passes as headless rendering) and blitted onto the swapchain image.
// Headless code never touches this file; without a display, openWindowSystem() fails cleanly.
#include <functional>
#include <vector>

#include <vulkan/vulkan.h>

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
  // One frame: polls events, lets `record` draw into `target`, blits the frame to the swapchain and
  // presents it. Waits for the previous frame first (one frame in flight).
  void frame(RenderTarget& target, const std::function<void(VkCommandBuffer)>& record);

private:
  void createSwapchain();
  void destroySwapchain();

  const Device& device_;
  GLFWwindow* window_ = nullptr;
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;
  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  VkExtent2D extent_{};
  std::vector<VkImage> images_;
  std::vector<VkSemaphore> renderDone_; // one per swapchain image: presentation may still hold the others
  VkSemaphore acquired_ = VK_NULL_HANDLE;
  VkFence inFlight_ = VK_NULL_HANDLE;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;
};

} // namespace btfx::engine
