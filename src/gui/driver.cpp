#include "bhadyn/gui/driver.hpp"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl2.h>

#include <cstdlib>
#include <stdexcept>
#include <vector>

namespace bhadyn::gui {

bool display_available() {
  const char* x = std::getenv("DISPLAY");
  const char* w = std::getenv("WAYLAND_DISPLAY");
  return (x != nullptr && *x != '\0') || (w != nullptr && *w != '\0');
}

struct WindowDriver::Impl {
  GLFWwindow* window = nullptr;
  std::unique_ptr<render::UiContext> ui;
  bool fixed_time = false;
  render::Image last;
  bool backends = false;
};

namespace {
void glfw_error(int code, const char* message) {
  std::fprintf(stderr, "GLFW error %d: %s\n", code, message);
}
}  // namespace

WindowDriver::WindowDriver(int width, int height, const render::UiOptions& options,
                           const std::string& title, bool fixed_time)
    : impl_(std::make_unique<Impl>()) {
  if (!display_available()) {
    throw std::runtime_error(
        "no display (DISPLAY is not set): run `bhadyn gui --headless --script FILE` or export "
        "plots with `bhadyn render PLOT CASE -o FILE.png`");
  }
  glfwSetErrorCallback(glfw_error);
  if (!glfwInit()) throw std::runtime_error("GLFW cannot connect to the display");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 2);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 1);
  glfwWindowHint(GLFW_RESIZABLE, fixed_time ? GLFW_FALSE : GLFW_TRUE);
  impl_->window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (impl_->window == nullptr) {
    glfwTerminate();
    throw std::runtime_error("GLFW cannot open a window with an OpenGL 2.1 context");
  }
  glfwMakeContextCurrent(impl_->window);
  glfwSwapInterval(fixed_time ? 0 : 1);
  if (glGetString(GL_VERSION) == nullptr) {
    glfwDestroyWindow(impl_->window);
    glfwTerminate();
    throw std::runtime_error("window GL context does not answer (GL dispatch / link order)");
  }
  impl_->fixed_time = fixed_time;
  impl_->ui = std::make_unique<render::UiContext>(options);
  ImGui_ImplGlfw_InitForOpenGL(impl_->window, true);
  ImGui_ImplOpenGL2_Init();
  impl_->backends = true;
}

WindowDriver::~WindowDriver() {
  if (impl_->backends) {
    impl_->ui->make_current();
    ImGui_ImplOpenGL2_Shutdown();
    ImGui_ImplGlfw_Shutdown();
  }
  impl_->ui.reset();
  if (impl_->window != nullptr) glfwDestroyWindow(impl_->window);
  glfwTerminate();
}

void WindowDriver::frame(const std::function<void()>& ui) {
  impl_->ui->make_current();
  // Another GL context may have been current since the last frame (File > Export report draws
  // its plots off-screen through OSMesa): GLX skips making current the context it still believes
  // current, and GL calls would go to the other one (a black window). Release, then bind.
  glfwMakeContextCurrent(nullptr);
  glfwMakeContextCurrent(impl_->window);
  glfwPollEvents();
  ImGui_ImplOpenGL2_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  if (impl_->fixed_time) ImGui::GetIO().DeltaTime = 1.0f / 60.0f;
  ImGui::NewFrame();
  ui();
  ImGui::Render();
  int w = 0;
  int h = 0;
  glfwGetFramebufferSize(impl_->window, &w, &h);
  glViewport(0, 0, w, h);
  glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL2_RenderDrawData(ImGui::GetDrawData());
  glFinish();
  if (impl_->fixed_time) {
    // Scripted: keep the pixels for `screenshot`. Read the back buffer before the swap: its
    // content is undefined afterwards.
    glReadBuffer(GL_BACK);
    impl_->last = render::read_framebuffer(w, h);
  }
  glfwSwapBuffers(impl_->window);
}

render::Image WindowDriver::capture() {
  return impl_->last;
}

bool WindowDriver::open() const {
  return !glfwWindowShouldClose(impl_->window);
}

void WindowDriver::set_title(const std::string& title) {
  glfwSetWindowTitle(impl_->window, title.c_str());
}

}  // namespace bhadyn::gui
