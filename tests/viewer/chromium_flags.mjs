// The flags of headless Chromium for the viewer's tests and measurements (docs/viewer.md,
// "Tests"): as root on a machine without a GPU or network, no sandbox (root), WebGL by the
// SwiftShader software renderer through ANGLE (--enable-unsafe-swiftshader allows it for
// WebGL), none of the background connections the closed network would refuse, and none of the
// browser's own pages that every new window preloads and a headless one never shows (the
// omnibox popups, chrome://omnibox-popup.top-chrome: a second renderer that took about 1 s of
// CPU per page opened, beside the page's own).
export const CHROMIUM_FLAGS = [
  '--no-sandbox',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--disable-quic',
  '--no-first-run',
  '--disable-features=PreloadTopChromeWebUI,WebUIOmniboxPopup,WebUIOmniboxAimPopup',
];
