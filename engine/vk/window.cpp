#include "engine/vk/window.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <algorithm>
#include <utility>
#include <vector>

#include "base/error.h"
#include "engine/vk/device.h"
#include "engine/vk/image.h"
#include "engine/vk/render_target.h"
#include "engine/vk/vk_check.h"

namespace btfx::engine {

std::vector<const char*> openWindowSystem() {
  if (!glfwInit()) {
    const char* why = nullptr;
    glfwGetError(&why);
    throw Failure(runtimeError(std::string("cannot open a window: ") + (why ? why : "glfwInit failed") +
                               " (is DISPLAY set? headless machines can use xvfb-run)"));
  }
  if (!glfwVulkanSupported()) throw Failure(runtimeError("cannot open a window: GLFW finds no Vulkan loader"));
  uint32_t count = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&count);
  if (!names) throw Failure(runtimeError("cannot open a window: no Vulkan surface extension for this window system"));
  return {names, names + count};
}

Window::Window(const Device& device, int width, int height, const char* title) : device_(device) {
  if (!device.presentable()) throw Failure(runtimeError("Window: the device was created headless"));
  try {
    create(width, height, title);
  } catch (...) {
    release(); // a failure after the window or the surface exists must not leak them
    throw;
  }
}

void Window::create(int width, int height, const char* title) {
  const Device& device = device_;
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  window_ = glfwCreateWindow(width, height, title, nullptr, nullptr);
  if (!window_) throw Failure(runtimeError("cannot create a window"));
  VK_CHECK(glfwCreateWindowSurface(device.instance(), window_, nullptr, &surface_));
  VkBool32 supported = VK_FALSE;
  VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR(device.physical(), device.queueFamily(), surface_, &supported));
  if (!supported) throw Failure(runtimeError(device.name() + " cannot present to this window"));

  glfwSetWindowUserPointer(window_, this);
  glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int) {
    if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
    auto* self = static_cast<Window*>(glfwGetWindowUserPointer(w));
    static const std::pair<int, Key> keys[] = {{GLFW_KEY_SPACE, Key::Space}, {GLFW_KEY_RIGHT, Key::Right}, {GLFW_KEY_LEFT, Key::Left},
                                               {GLFW_KEY_C, Key::C},         {GLFW_KEY_A, Key::A},         {GLFW_KEY_F, Key::F},
                                               {GLFW_KEY_M, Key::M},         {GLFW_KEY_P, Key::P},         {GLFW_KEY_S, Key::S},         {GLFW_KEY_H, Key::H},         {GLFW_KEY_ESCAPE, Key::Escape}};
    for (const auto& [code, k] : keys)
      if (code == key) self->input_.keys.push_back(k);
  });
  glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double y) {
    static_cast<Window*>(glfwGetWindowUserPointer(w))->input_.scroll += y;
  });
  glfwSetFramebufferSizeCallback(window_, [](GLFWwindow* w, int, int) {
    static_cast<Window*>(glfwGetWindowUserPointer(w))->resized_ = true;
  });
  glfwGetCursorPos(window_, &cursorX_, &cursorY_);
  createSwapchain();
}

void Window::poll() {
  glfwPollEvents();
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  // A minimised window has no size: wait until it has one again rather than make an empty swapchain.
  while ((w == 0 || h == 0) && !glfwWindowShouldClose(window_)) {
    glfwWaitEvents();
    glfwGetFramebufferSize(window_, &w, &h);
  }
  if (resized_) {
    resized_ = false;
    presentPending(); // its image belongs to the swapchain about to be replaced
    createSwapchain();
  }
}

void Window::resize(int width, int height) {
  glfwSetWindowSize(window_, width, height);
  // X applies the request asynchronously: wait for it, so a scripted run sees the new size at the frame
  // it asked for it.
  for (int i = 0; i < 100; ++i) {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    if (w == width && h == height) break;
    glfwWaitEventsTimeout(0.01);
  }
  resized_ = true; // whether or not its event has arrived yet
}

VkFormat Window::targetFormat() const {
  return RenderTarget::supportsColorFormat(format_) ? format_ : RenderTarget::kColorFormat;
}

void Window::setTitle(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }

WindowInput Window::takeInput() {
  WindowInput in = std::move(input_);
  input_ = {};
  double x = 0, y = 0;
  glfwGetCursorPos(window_, &x, &y);
  in.left = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  in.right = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
  in.shift = glfwGetKey(window_, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS || glfwGetKey(window_, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
  in.dx = x - cursorX_, in.dy = y - cursorY_;
  cursorX_ = x, cursorY_ = y;
  return in;
}

void Window::createSwapchain() {
  VkSurfaceCapabilitiesKHR caps;
  VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(device_.physical(), surface_, &caps));
  uint32_t count = 0;
  VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(device_.physical(), surface_, &count, nullptr));
  std::vector<VkSurfaceFormatKHR> formats(count);
  VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(device_.physical(), surface_, &count, formats.data()));
  if (formats.empty()) throw Failure(runtimeError("the window surface offers no formats"));
  // An sRGB format, so the blit from the linear frame encodes sRGB as the PNG path does.
  VkSurfaceFormatKHR format = formats[0];
  for (const auto& f : formats)
    if (f.format == VK_FORMAT_B8G8R8A8_SRGB || f.format == VK_FORMAT_R8G8B8A8_SRGB) format = f;

  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  extent_ = caps.currentExtent.width != UINT32_MAX
                ? caps.currentExtent
                : VkExtent2D{std::clamp(uint32_t(w), caps.minImageExtent.width, caps.maxImageExtent.width),
                             std::clamp(uint32_t(h), caps.minImageExtent.height, caps.maxImageExtent.height)};
  VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  info.surface = surface_;
  // One more than the least, so that a frame can be acquired while the previous one waits to be presented.
  info.minImageCount = std::max(caps.minImageCount + 1, 2u);
  if (caps.maxImageCount) info.minImageCount = std::min(info.minImageCount, caps.maxImageCount);
  info.imageFormat = format_ = format.format;
  info.imageColorSpace = format.colorSpace;
  info.imageExtent = extent_;
  info.imageArrayLayers = 1;
  info.imageUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.preTransform = caps.currentTransform;
  info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
  // Mailbox where offered: a frame is shown at the next refresh without the renderer waiting for it, so a
  // frame slower than the refresh is not rounded up to whole refresh periods (on lavapipe most are).
  // FIFO otherwise: always available.
  info.presentMode = VK_PRESENT_MODE_FIFO_KHR;
  uint32_t modeCount = 0;
  VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(device_.physical(), surface_, &modeCount, nullptr));
  std::vector<VkPresentModeKHR> modes(modeCount);
  VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(device_.physical(), surface_, &modeCount, modes.data()));
  if (std::find(modes.begin(), modes.end(), VK_PRESENT_MODE_MAILBOX_KHR) != modes.end()) {
    info.presentMode = VK_PRESENT_MODE_MAILBOX_KHR;
    info.minImageCount = std::max(info.minImageCount, caps.minImageCount + 2);
    if (caps.maxImageCount) info.minImageCount = std::min(info.minImageCount, caps.maxImageCount);
  }
  info.clipped = VK_TRUE;
  info.oldSwapchain = swapchain_;
  VkSwapchainKHR created;
  VK_CHECK(vkCreateSwapchainKHR(device_.handle(), &info, nullptr, &created));
  destroySwapchain();
  swapchain_ = created;
  VK_CHECK(vkGetSwapchainImagesKHR(device_.handle(), swapchain_, &count, nullptr));
  // A frame is acquired while the previous one waits to be presented: two images held at once, which
  // needs one more image than the surface's least (a surface whose most is its least gets presents at once).
  deferPresent_ = count > caps.minImageCount;
  images_.resize(count);
  VK_CHECK(vkGetSwapchainImagesKHR(device_.handle(), swapchain_, &count, images_.data()));
  VkSemaphoreCreateInfo semaphoreInfo{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  renderDone_.resize(count);
  for (auto& s : renderDone_) VK_CHECK(vkCreateSemaphore(device_.handle(), &semaphoreInfo, nullptr, &s));
}

void Window::destroySwapchain() {
  if (!swapchain_) return;
  vkDeviceWaitIdle(device_.handle());
  for (VkSemaphore s : renderDone_) vkDestroySemaphore(device_.handle(), s, nullptr);
  renderDone_.clear();
  vkDestroySwapchainKHR(device_.handle(), swapchain_, nullptr);
  swapchain_ = VK_NULL_HANDLE;
}

Window::~Window() { release(); }

void Window::release() {
  // The last frame. Teardown must not throw: a present that fails here (a lost device) shows nothing less.
  if (swapchain_) {
    try {
      presentPending();
    } catch (const Failure&) {
    }
  }
  vkDeviceWaitIdle(device_.handle());
  destroySwapchain();
  for (VkSemaphore s : acquired_) vkDestroySemaphore(device_.handle(), s, nullptr);
  acquired_.clear();
  if (surface_) vkDestroySurfaceKHR(device_.instance(), surface_, nullptr);
  if (window_) glfwDestroyWindow(window_);
  surface_ = VK_NULL_HANDLE, window_ = nullptr;
  glfwTerminate();
}

bool Window::shouldClose() const { return glfwWindowShouldClose(window_); }

void Window::frame(FrameContext& frames, RenderTarget& target, const std::function<void(Frame&)>& record) {
  if (stale_) { // the last present said the swapchain no longer matches the window
    presentPending();
    stale_ = false;
    createSwapchain();
  }
  while (acquired_.size() < frames.framesInFlight()) {
    VkSemaphoreCreateInfo semaphoreInfo{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    VK_CHECK(vkCreateSemaphore(device_.handle(), &semaphoreInfo, nullptr, &acquired_.emplace_back()));
  }
  Frame& f = frames.begin();
  const VkSemaphore acquired = acquired_[frames.slot()];
  uint32_t index = 0;
  VkResult r = vkAcquireNextImageKHR(device_.handle(), swapchain_, UINT64_MAX, acquired, VK_NULL_HANDLE, &index);
  if (r == VK_ERROR_OUT_OF_DATE_KHR) {
    frames.submit(); // an empty frame: the semaphore was not signalled; try again next frame
    presentPending();
    createSwapchain();
    return;
  }
  if (r != VK_SUBOPTIMAL_KHR) VK_CHECK(r);

  const VkCommandBuffer cmd = f.cmd();
  record(f);
  transitionImage(cmd, images_[index], VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                  VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
  target.recordBlit(cmd, images_[index], extent_, format_);
  transitionImage(cmd, images_[index], VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                  VK_IMAGE_LAYOUT_PRESENT_SRC_KHR);

  // The previous frame is presented now, after this one is recorded and before it is submitted: a
  // software driver's present waits for the queue to finish and copies the image to the window system,
  // so presenting at once would keep this frame's planning from overlapping the previous frame's GPU work,
  // and presenting after this submit would wait for this frame too.
  presentPending();

  VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  wait.semaphore = acquired;
  wait.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  signal.semaphore = renderDone_[index];
  signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  frames.submit({&wait, 1}, {&signal, 1});
  pending_ = index;
  if (!deferPresent_) presentPending();
}

void Window::presentPending() {
  if (!pending_) return;
  const uint32_t index = *pending_;
  pending_.reset();
  VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  present.waitSemaphoreCount = 1;
  present.pWaitSemaphores = &renderDone_[index];
  present.swapchainCount = 1;
  present.pSwapchains = &swapchain_;
  present.pImageIndices = &index;
  const VkResult r = vkQueuePresentKHR(device_.queue(), &present);
  // Not recreated here: the frame being recorded may blit into this swapchain's images.
  if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR) stale_ = true;
  else VK_CHECK(r);
}

} // namespace btfx::engine
