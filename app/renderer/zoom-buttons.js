'use strict';
// Zoom buttons for the blocks, in the row over the workspace rather than Blockly's own zoom
// controls inside it: on a school laptop (1024 px wide) the workspace is about 330 px wide, and
// Blockly's column of controls sat over a third of it, on the very blocks a child drags
// (a lesson's program block among them). Ctrl + mouse wheel zooms as before.

/**
 * @param {{Blockly: object, workspace: object, buttons: {zoomIn: HTMLButtonElement, zoomOut: HTMLButtonElement, reset: HTMLButtonElement}}} deps
 *   workspace: the Blockly workspace (its zoom options are the injected ones)
 */
function installZoomButtons({ Blockly, workspace, buttons }) {
  const { startScale, minScale, maxScale } = workspace.options.zoomOptions;
  // At the smallest or largest size the button that cannot go further is off.
  const refresh = () => {
    buttons.zoomIn.disabled = workspace.scale >= maxScale;
    buttons.zoomOut.disabled = workspace.scale <= minScale;
  };
  buttons.zoomIn.addEventListener('click', () => workspace.zoomCenter(1));
  buttons.zoomOut.addEventListener('click', () => workspace.zoomCenter(-1));
  // Back to the size the workspace started with, the blocks in the middle.
  buttons.reset.addEventListener('click', () => {
    workspace.setScale(startScale);
    workspace.scrollCenter();
  });
  workspace.addChangeListener((event) => {
    if (event.type === Blockly.Events.VIEWPORT_CHANGE) refresh();
  });
  refresh();
}

module.exports = { installZoomButtons };
