#include "window.h"

#include <cstdio>
#include <cstdlib>
#include <opencv2/highgui.hpp>

namespace rst {

bool display_available() {
  auto set = [](const char* name) {
    const char* value = std::getenv(name);
    return value != nullptr && value[0] != '\0';
  };
  return !set("RST_HEADLESS") && (set("DISPLAY") || set("WAYLAND_DISPLAY"));
}

void run_window(const std::string& title, float angle, const std::function<cv::Mat(float angle)>& render) {
  cv::namedWindow(title, cv::WINDOW_AUTOSIZE);
  std::printf("angle: %g\n", angle);
  std::fflush(stdout);
  while (true) {
    cv::imshow(title, render(angle));
    const int key = cv::waitKey(10);
    if (key == 27) break;
    if (cv::getWindowProperty(title, cv::WND_PROP_VISIBLE) < 1) break;
    if (key == 'a' || key == 'd') {
      angle += key == 'a' ? 10.0f : -10.0f;
      std::printf("angle: %g\n", angle);
      std::fflush(stdout);
    }
  }
  cv::destroyAllWindows();
}

}  // namespace rst
