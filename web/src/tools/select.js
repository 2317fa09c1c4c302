// @ts-check
// Select: click a part to select it (tinted); Delete, Duplicate and Mirror act on it. Clicking empty space selects
// nothing.

/** @returns {import('../app.js').Tool} */
export function selectTool() {
  return {
    name: 'select',
    key: 's',
    hint: 'Select: click a part, then Delete (key or button), Duplicate or Mirror. Right-drag orbits.',
    down(app, px) {
      const part = app.rig.pickPart(px);
      app.selectPart(part);
      if (part >= 0) app.ui.setStatus(`part ${part} selected: Delete, Duplicate or Mirror`);
    },
    move() {},
    up() {},
    cancel() {},
  };
}
