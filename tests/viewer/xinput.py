"""Synthetic keyboard and mouse input for a window on an X display, through the
XTest extension (libXtst) by ctypes: no third-party Python module needed.

Each press, release and move is followed by `settle(what)` (viewertest.Viewer.settle):
it returns once the viewer has drawn frames that read that event. The viewer queues
every event from GLFW's callbacks, so `taps` and `quick_click` send several events
inside one frame on purpose, to test that none is lost."""
import ctypes
import ctypes.util
import time

from viewertest import WAIT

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
_x11.XkbKeycodeToKeysym.restype = ctypes.c_ulong
_x11.XkbKeycodeToKeysym.argtypes = [ctypes.c_void_p, ctypes.c_ubyte, ctypes.c_int, ctypes.c_int]
_x11.XResizeWindow.argtypes = [ctypes.c_void_p, ctypes.c_ulong, ctypes.c_uint, ctypes.c_uint]
_x11.XCloseDisplay.argtypes = [ctypes.c_void_p]
_xtst.XTestFakeKeyEvent.argtypes = [ctypes.c_void_p, ctypes.c_uint, ctypes.c_int, ctypes.c_ulong]
_xtst.XTestFakeButtonEvent.argtypes = [ctypes.c_void_p, ctypes.c_uint, ctypes.c_int, ctypes.c_ulong]
_xtst.XTestFakeMotionEvent.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_int, ctypes.c_int, ctypes.c_ulong]


# The keysym names of the characters type_text types that are not their own name.
KEYSYM_NAMES = {"/": "slash", "-": "minus", "_": "underscore", ".": "period", "~": "asciitilde", " ": "space",
                "+": "plus", ",": "comma", ":": "colon", "=": "equal"}


class Display:
    def __init__(self, name, settle):
        self.d = _x11.XOpenDisplay(name.encode())
        if not self.d:
            raise AssertionError(f"cannot open X display {name}")
        self.settle = settle

    def close(self):
        _x11.XCloseDisplay(self.d)

    def find_window(self, title, timeout=WAIT):
        """The top-level window called `title`, waiting for it to appear."""
        end = time.monotonic() + timeout
        while time.monotonic() < end:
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
            time.sleep(0.2)  # polling the window list
        raise AssertionError(f"no window called {title!r} appeared within {timeout} s")

    def _flush(self):
        _x11.XSync(self.d, 0)

    def _keycode(self, name):
        return _x11.XKeysymToKeycode(self.d, _x11.XStringToKeysym(name.encode()))

    def _send_key(self, name, down, may_quit=False):
        _xtst.XTestFakeKeyEvent(self.d, self._keycode(name), 1 if down else 0, 0)
        self._flush()
        self.settle(f"{'pressing' if down else 'releasing'} key {name}", exit_ok=may_quit)

    def _send_button(self, button, down):
        _xtst.XTestFakeButtonEvent(self.d, button, 1 if down else 0, 0)
        self._flush()
        self.settle(f"{'pressing' if down else 'releasing'} mouse button {button}")

    def move(self, x, y):
        _xtst.XTestFakeMotionEvent(self.d, -1, x, y, 0)
        self._flush()
        self.settle(f"moving the pointer to ({x}, {y})")

    def key(self, name, ctrl=False, may_quit=False):
        """Presses and releases a key (an X keysym name: "s", "Escape", "space"), with
        Control held around it when ctrl. may_quit: the viewer may exit on it (the
        caller checks whether it did)."""
        if ctrl:
            self._send_key("Control_L", True)
        self._send_key(name, True, may_quit)
        self._send_key(name, False, may_quit)
        if ctrl:
            self._send_key("Control_L", False, may_quit)

    def taps(self, name, count, hold=0.01, gap=0.01):
        """`count` taps of a key, each held `hold` seconds, `gap` apart, all sent before
        any frame is waited for: at a slow frame rate several fall inside one frame
        (the durations are the input's own, not waits for the viewer). Then settles."""
        code = self._keycode(name)
        for _ in range(count):
            _xtst.XTestFakeKeyEvent(self.d, code, 1, 0)
            self._flush()
            time.sleep(hold)
            _xtst.XTestFakeKeyEvent(self.d, code, 0, 0)
            self._flush()
            time.sleep(gap)
        self.settle(f"{count} taps of {name}")

    def tap(self, name, ctrl=False, may_quit=False):
        """Presses and releases a key at once (0 ms), with Control around it when ctrl, then
        settles: the press and the release reach the viewer inside one frame."""
        code = self._keycode(name)
        if ctrl:
            _xtst.XTestFakeKeyEvent(self.d, self._keycode("Control_L"), 1, 0)
        _xtst.XTestFakeKeyEvent(self.d, code, 1, 0)
        _xtst.XTestFakeKeyEvent(self.d, code, 0, 0)
        if ctrl:
            _xtst.XTestFakeKeyEvent(self.d, self._keycode("Control_L"), 0, 0)
        self._flush()
        self.settle(f"a tap of {'Ctrl+' if ctrl else ''}{name}", exit_ok=may_quit)

    def _stroke(self, ch):
        """(keycode, shifted): the key that types `ch` on the display's keyboard map."""
        sym = _x11.XStringToKeysym(KEYSYM_NAMES.get(ch, ch).encode())
        code = _x11.XKeysymToKeycode(self.d, sym) if sym else 0
        for level in (0, 1):
            if code and _x11.XkbKeycodeToKeysym(self.d, code, 0, level) == sym:
                return code, level == 1
        raise AssertionError(f"no key types {ch!r} on this display")

    def type_text(self, text):
        """Types `text`, every key tapped at once (0 ms, Shift around the shifted ones), all
        sent before any frame is waited for; then settles."""
        shift = self._keycode("Shift_L")
        for ch in text:
            code, shifted = self._stroke(ch)
            if shifted:
                _xtst.XTestFakeKeyEvent(self.d, shift, 1, 0)
            _xtst.XTestFakeKeyEvent(self.d, code, 1, 0)
            _xtst.XTestFakeKeyEvent(self.d, code, 0, 0)
            if shifted:
                _xtst.XTestFakeKeyEvent(self.d, shift, 0, 0)
        self._flush()
        self.settle(f"typing {text!r}")

    def quick_click(self, x, y):
        """Moves to (x, y), presses and releases the left button at once, then settles:
        the move and the click reach the viewer inside one frame."""
        _xtst.XTestFakeMotionEvent(self.d, -1, x, y, 0)
        _xtst.XTestFakeButtonEvent(self.d, 1, 1, 0)
        _xtst.XTestFakeButtonEvent(self.d, 1, 0, 0)
        self._flush()
        self.settle(f"a quick move and click at ({x}, {y})")

    def drag(self, button, start, end, steps=10):
        """Holds `button` (1 left, 2 middle, 3 right; 4 and 5 the wheel) from start to end."""
        self.move(*start)
        self._send_button(button, True)
        for i in range(1, steps + 1):
            self.move(start[0] + (end[0] - start[0]) * i // steps, start[1] + (end[1] - start[1]) * i // steps)
        self._send_button(button, False)

    def click(self, x, y, ctrl=False):
        self.move(x, y)
        if ctrl:
            self._send_key("Control_L", True)
        self._send_button(1, True)
        self._send_button(1, False)
        if ctrl:
            self._send_key("Control_L", False)

    def resize(self, window, width, height):
        _x11.XResizeWindow(self.d, window, width, height)
        self._flush()
        self.settle(f"resizing the window to {width}x{height}")
