// @ts-check
// View: the left button (one finger) orbits, the wheel zooms, the right button pans (three.js OrbitControls).

/** @returns {import('../app.js').Tool} */
export function viewTool() {
  return {
    name: 'view',
    key: 'v',
    hint: 'View: left-drag orbits, wheel zooms, right-drag pans.',
    leftOrbits: true,
    down() {},
    move() {},
    up() {},
    cancel() {},
  };
}
