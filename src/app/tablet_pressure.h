#pragma once
// Pen pressure from a graphics tablet through XInput2 on X11. GLFW has no pressure API,
// but gives the X display; the tablet's "Abs Pressure" valuator is read by querying the
// device (XIQueryDevice), which leaves GLFW's own event queue untouched.

#include <memory>
#include <optional>
#include <string>

namespace overcoat::app {

class TabletPressure {
 public:
  // Looks for a tablet on the X display GLFW opened (GLFW must be initialised). Without X11
  // or XInput2 there is no tablet: sample() gives nullopt.
  TabletPressure();
  ~TabletPressure();
  TabletPressure(const TabletPressure&) = delete;
  TabletPressure& operator=(const TabletPressure&) = delete;

  // Whether a device with a pressure valuator was found.
  bool available() const;
  // The tablet's name ("Wacom Intuos Pro M Pen stylus"), "" when none.
  std::string deviceName() const;
  // Current pressure normalised to 0..1, or nullopt when there is no tablet or the pen is
  // not touching (pressure 0: the pointer is likely a mouse).
  std::optional<double> sample() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace overcoat::app
