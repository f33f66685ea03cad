#pragma once

#include <functional>
#include <opencv2/core.hpp>
#include <string>

namespace rst {

// True when a window can be opened: DISPLAY or WAYLAND_DISPLAY is set and RST_HEADLESS is not.
// (OpenCV's window aborts the process when there is no display; callers write a PNG instead.)
bool display_available();

// The course's interactive loop: shows render(angle) in an OpenCV window titled `title`;
// 'a' adds 10 degrees, 'd' subtracts 10, Esc (or closing the window) quits. Each change of angle
// prints "angle: <degrees>" on stdout, so the keys can be checked from outside.
void run_window(const std::string& title, float angle, const std::function<cv::Mat(float angle)>& render);

}  // namespace rst
