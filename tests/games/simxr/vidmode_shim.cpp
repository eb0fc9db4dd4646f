// A preloaded stand-in for XF86VidModeGetAllModeLines, for running Debian's hello_xr under
// Xvfb: its window code (gfxwrapper) asks for the screen's video modes unconditionally and
// reads the answer even when the X server lacks the XFree86-VidMode extension, which Xvfb
// does. With the extension present the real function answers; without it, one mode of the
// screen's size at 60 Hz, allocated as Xlib does (hello_xr frees it with XFree).

#include <dlfcn.h>

#include <cstdlib>

#include <X11/Xlib.h>
#include <X11/extensions/xf86vmode.h>

extern "C" __attribute__((visibility("default"))) Bool XF86VidModeGetAllModeLines(
    Display* display, int screen, int* count, XF86VidModeModeInfo*** modes) {
  using Function = Bool (*)(Display*, int, int*, XF86VidModeModeInfo***);
  static const auto real =
      reinterpret_cast<Function>(dlsym(RTLD_NEXT, "XF86VidModeGetAllModeLines"));
  int event_base = 0, error_base = 0;
  if (real != nullptr && XF86VidModeQueryExtension(display, &event_base, &error_base))
    return real(display, screen, count, modes);
  // The array and its one mode in one block, as Xlib allocates them.
  auto* block = static_cast<char*>(
      std::calloc(1, sizeof(XF86VidModeModeInfo*) + sizeof(XF86VidModeModeInfo)));
  if (block == nullptr)
    return False;
  auto** list = reinterpret_cast<XF86VidModeModeInfo**>(block);
  auto* mode = reinterpret_cast<XF86VidModeModeInfo*>(block + sizeof(XF86VidModeModeInfo*));
  mode->hdisplay = static_cast<unsigned short>(DisplayWidth(display, screen));
  mode->vdisplay = static_cast<unsigned short>(DisplayHeight(display, screen));
  mode->htotal = mode->hdisplay;
  mode->vtotal = mode->vdisplay;
  mode->dotclock = static_cast<unsigned>(60u * mode->htotal * mode->vtotal / 1000u);  // kHz
  list[0] = mode;
  *count = 1;
  *modes = list;
  return True;
}
