#include "app/tablet_pressure.h"

#ifdef OVERCOAT_HAVE_XINPUT2
#include <X11/Xlib.h>
#include <X11/extensions/XInput2.h>

// From GLFW's X11 build (glfw3native.h, whose GLFW_EXPOSE_NATIVE_X11 path also needs the
// Xrandr headers, which nothing else here uses). Returns nullptr when GLFW is not on X11.
extern "C" Display* glfwGetX11Display(void);
#endif

namespace overcoat::app {

struct TabletPressure::Impl {
#ifdef OVERCOAT_HAVE_XINPUT2
  Display* display = nullptr;
  int deviceId = -1;
  int valuator = -1;
  double minValue = 0.0, maxValue = 1.0;
#endif
  std::string name;
};

TabletPressure::TabletPressure() : impl_(std::make_unique<Impl>()) {
#ifdef OVERCOAT_HAVE_XINPUT2
  Display* display = glfwGetX11Display();
  if (!display) return;
  int opcode = 0, event = 0, error = 0;
  if (!XQueryExtension(display, "XInputExtension", &opcode, &event, &error)) return;
  int major = 2, minor = 0;
  if (XIQueryVersion(display, &major, &minor) != Success) return;
  const Atom pressureAtom = XInternAtom(display, "Abs Pressure", True);
  if (pressureAtom == None) return;
  int count = 0;
  XIDeviceInfo* devices = XIQueryDevice(display, XIAllDevices, &count);
  for (int d = 0; d < count && impl_->deviceId < 0; ++d) {
    const XIDeviceInfo& dev = devices[d];
    if (dev.use != XISlavePointer && dev.use != XIFloatingSlave) continue;
    for (int c = 0; c < dev.num_classes; ++c) {
      if (dev.classes[c]->type != XIValuatorClass) continue;
      const auto* v = reinterpret_cast<const XIValuatorClassInfo*>(dev.classes[c]);
      if (v->label != pressureAtom || !(v->max > v->min)) continue;
      impl_->display = display;
      impl_->deviceId = dev.deviceid;
      impl_->valuator = v->number;
      impl_->minValue = v->min;
      impl_->maxValue = v->max;
      impl_->name = dev.name ? dev.name : "tablet";
      break;
    }
  }
  XIFreeDeviceInfo(devices);
#endif
}

TabletPressure::~TabletPressure() = default;

bool TabletPressure::available() const {
#ifdef OVERCOAT_HAVE_XINPUT2
  return impl_->deviceId >= 0;
#else
  return false;
#endif
}

std::string TabletPressure::deviceName() const { return impl_->name; }

std::optional<double> TabletPressure::sample() const {
#ifdef OVERCOAT_HAVE_XINPUT2
  if (impl_->deviceId < 0) return std::nullopt;
  int count = 0;
  XIDeviceInfo* info = XIQueryDevice(impl_->display, impl_->deviceId, &count);
  std::optional<double> pressure;
  for (int d = 0; d < count && !pressure; ++d)
    for (int c = 0; c < info[d].num_classes; ++c) {
      if (info[d].classes[c]->type != XIValuatorClass) continue;
      const auto* v = reinterpret_cast<const XIValuatorClassInfo*>(info[d].classes[c]);
      if (v->number != impl_->valuator) continue;
      const double p = (v->value - impl_->minValue) / (impl_->maxValue - impl_->minValue);
      if (p > 0.0) pressure = p > 1.0 ? 1.0 : p;
      break;
    }
  XIFreeDeviceInfo(info);
  return pressure;
#else
  return std::nullopt;
#endif
}

}  // namespace overcoat::app
