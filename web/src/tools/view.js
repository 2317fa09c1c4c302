// @ts-check
// View: the left button orbits, the wheel zooms, the right button pans (three.js OrbitControls); the model is
// shown posed.

/** @returns {import('../app.js').Tool} */
export function viewTool() {
  return {
    name: 'view',
    key: 'v',
    hint: 'View: left-drag orbits, wheel zooms, right-drag pans.',
    leftOrbits: true,
    showsPose: true,
    down() {},
    move() {},
    up() {},
  };
}
