"""Synthetic keyboard and mouse input for a window on an X display, through the
XTest extension (libXtst) by ctypes: no third-party Python module needed."""
import ctypes
import ctypes.util
import time

_x11 = ctypes.CDLL(ctypes.util.find_library("X11") or "libX11.so.6")
_xtst = ctypes.CDLL(ctypes.util.find_library("Xtst") or "libXtst.so.6")

_x11.XOpenDisplay.restype = ctypes.c_void_p
_x11.XOpenDisplay.argtypes = [ctypes.c_char_p]
_x11.XDefaultRootWindow.restype = ctypes.c_ulong
_x11.XDefaultRootWindow.argtypes = [ctypes.c_void_p]
_x11.XQueryTree.argtypes = [ctypes.c_void_p, ctypes.c_ulong, ctypes.POINTER(ctypes.c_ulong),
                            ctypes.POINTER(ctypes.c_ulong), ctypes.POINTER(ctypes.POINTER(ctypes.c_ulong)),
                            ctypes.POINTER(ctypes.c_uint)]
_x11.XFetchName.argtypes = [ctypes.c_void_p, ctypes.c_ulong, ctypes.POINTER(ctypes.c_char_p)]
_x11.XFree.argtypes = [ctypes.c_void_p]
_x11.XFlush.argtypes = [ctypes.c_void_p]
_x11.XSync.argtypes = [ctypes.c_void_p, ctypes.c_int]
_x11.XStringToKeysym.restype = ctypes.c_ulong
_x11.XStringToKeysym.argtypes = [ctypes.c_char_p]
_x11.XKeysymToKeycode.restype = ctypes.c_ubyte
_x11.XKeysymToKeycode.argtypes = [ctypes.c_void_p, ctypes.c_ulong]
_x11.XResizeWindow.argtypes = [ctypes.c_void_p, ctypes.c_ulong, ctypes.c_uint, ctypes.c_uint]
_x11.XCloseDisplay.argtypes = [ctypes.c_void_p]
_xtst.XTestFakeKeyEvent.argtypes = [ctypes.c_void_p, ctypes.c_uint, ctypes.c_int, ctypes.c_ulong]
_xtst.XTestFakeButtonEvent.argtypes = [ctypes.c_void_p, ctypes.c_uint, ctypes.c_int, ctypes.c_ulong]
_xtst.XTestFakeMotionEvent.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_int, ctypes.c_int, ctypes.c_ulong]


class Display:
    def __init__(self, name):
        self.d = _x11.XOpenDisplay(name.encode())
        if not self.d:
            raise AssertionError(f"cannot open X display {name}")

    def close(self):
        _x11.XCloseDisplay(self.d)

    def find_window(self, title, timeout=60.0):
        """The top-level window called `title`, waiting for it to appear."""
        end = time.time() + timeout
        while time.time() < end:
            root, parent = ctypes.c_ulong(), ctypes.c_ulong()
            children, count = ctypes.POINTER(ctypes.c_ulong)(), ctypes.c_uint()
            _x11.XQueryTree(self.d, _x11.XDefaultRootWindow(self.d), ctypes.byref(root), ctypes.byref(parent),
                            ctypes.byref(children), ctypes.byref(count))
            found = None
            for i in range(count.value):
                name = ctypes.c_char_p()
                if _x11.XFetchName(self.d, children[i], ctypes.byref(name)) and name.value:
                    if name.value.decode() == title:
                        found = children[i]
                    _x11.XFree(name)
            if children:
                _x11.XFree(children)
            if found:
                return found
            time.sleep(0.2)
        raise AssertionError(f"no window called {title!r} appeared")

    def _flush(self):
        _x11.XSync(self.d, 0)

    def move(self, x, y):
        _xtst.XTestFakeMotionEvent(self.d, -1, x, y, 0)
        self._flush()

    def key(self, name, hold=1.0, ctrl=False):
        """Presses and releases a key (an X keysym name: "s", "Escape", "space")
        long enough for a frame to see it down (ImGui 1.86 reads key state per frame)."""
        code = _x11.XKeysymToKeycode(self.d, _x11.XStringToKeysym(name.encode()))
        ctrl_code = _x11.XKeysymToKeycode(self.d, _x11.XStringToKeysym(b"Control_L"))
        if ctrl:
            _xtst.XTestFakeKeyEvent(self.d, ctrl_code, 1, 0)
        _xtst.XTestFakeKeyEvent(self.d, code, 1, 0)
        self._flush()
        time.sleep(hold)
        _xtst.XTestFakeKeyEvent(self.d, code, 0, 0)
        if ctrl:
            _xtst.XTestFakeKeyEvent(self.d, ctrl_code, 0, 0)
        self._flush()

    def drag(self, button, start, end, steps=10, pause=0.1):
        """Holds `button` (1 left, 2 middle, 3 right) from start to end."""
        self.move(*start)
        time.sleep(pause)
        _xtst.XTestFakeButtonEvent(self.d, button, 1, 0)
        self._flush()
        for i in range(1, steps + 1):
            time.sleep(pause)
            self.move(start[0] + (end[0] - start[0]) * i // steps, start[1] + (end[1] - start[1]) * i // steps)
        time.sleep(pause)
        _xtst.XTestFakeButtonEvent(self.d, button, 0, 0)
        self._flush()

    def click(self, x, y, ctrl=False, hold=0.4):
        ctrl_code = _x11.XKeysymToKeycode(self.d, _x11.XStringToKeysym(b"Control_L"))
        self.move(x, y)
        time.sleep(0.2)
        if ctrl:
            _xtst.XTestFakeKeyEvent(self.d, ctrl_code, 1, 0)
            self._flush()
            time.sleep(hold)
        _xtst.XTestFakeButtonEvent(self.d, 1, 1, 0)
        self._flush()
        time.sleep(hold)
        _xtst.XTestFakeButtonEvent(self.d, 1, 0, 0)
        if ctrl:
            _xtst.XTestFakeKeyEvent(self.d, ctrl_code, 0, 0)
        self._flush()

    def resize(self, window, width, height):
        _x11.XResizeWindow(self.d, window, width, height)
        self._flush()
