// The flags of headless Chromium for the viewer's tests and measurements (docs/viewer.md,
// "Tests"): as root on a machine without a GPU or network, no sandbox (root), WebGL by the
// SwiftShader software renderer through ANGLE (--enable-unsafe-swiftshader allows it for
// WebGL), and none of the background connections the closed network would refuse.
export const CHROMIUM_FLAGS = [
  '--no-sandbox',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--disable-quic',
  '--no-first-run',
];
