'use strict';
// Builds programs the way a child does: opens a toolbox category and drags a block from its
// flyout onto a connection in the workspace, with the real mouse. Positions come from
// Blockly (connections in workspace units, mapped to the screen), so drops are exact.

/** Screen position of a connection: the target block's input, or 'next' after it. */
async function targetPoint(page, { blockId, input }) {
  return page.evaluate(({ blockId, input }) => {
    const { Blockly, editor } = window.evobotStudio;
    const ws = editor.workspace;
    const block = ws.getBlockById(blockId);
    if (!block) throw new Error(`no block ${blockId}`);
    const connection = input === 'next' ? block.nextConnection : block.getInput(input).connection;
    const p = Blockly.utils.svgMath.wsToScreenCoordinates(ws, new Blockly.utils.Coordinate(connection.x, connection.y));
    return { x: p.x, y: p.y };
  }, { blockId, input });
}

/** Screen position of the connection a flyout block attaches by (previous or output). */
async function flyoutBlockPoint(page, type) {
  return page.evaluate((type) => {
    const { Blockly, editor } = window.evobotStudio;
    const flyoutWs = editor.workspace.getToolbox().getFlyout().getWorkspace();
    const block = flyoutWs.getTopBlocks(false).find((b) => b.type === type);
    if (!block) throw new Error(`no ${type} block in the open flyout`);
    const connection = block.previousConnection || block.outputConnection;
    const p = Blockly.utils.svgMath.wsToScreenCoordinates(flyoutWs, new Blockly.utils.Coordinate(connection.x, connection.y));
    return { x: p.x, y: p.y };
  }, type);
}

const blockIds = (page) => page.evaluate(() => window.evobotStudio.editor.workspace.getAllBlocks(false).map((b) => b.id));

/**
 * Drags a block of `type` from toolbox `category` onto `target` ({blockId, input}) and
 * returns the new block's id.
 */
async function dragBlock(page, category, type, target) {
  const before = new Set(await blockIds(page));
  await page.getByRole('treeitem', { name: category, exact: true }).click();
  await page.waitForTimeout(150);
  const from = await flyoutBlockPoint(page, type);
  const to = await targetPoint(page, target);
  // Grab just inside the block, beside the connection, and drop with the same offset.
  const grab = { x: from.x + 8, y: from.y + 6 };
  await page.mouse.move(grab.x, grab.y);
  await page.mouse.down();
  await page.mouse.move(grab.x + 20, grab.y + 10, { steps: 4 });
  await page.mouse.move(to.x + 8, to.y + 6, { steps: 12 });
  await page.mouse.up();
  await page.waitForTimeout(100);
  const added = (await blockIds(page)).filter((id) => !before.has(id));
  const created = await page.evaluate(({ added, type }) => added.find((id) => window.evobotStudio.editor.workspace.getBlockById(id).type === type), { added, type });
  if (!created) throw new Error(`dragging ${type} from ${category} made no block`);
  return created;
}

/** The id of the program hat block. */
const programBlockId = (page) => page.evaluate(() => window.evobotStudio.editor.workspace.getTopBlocks(false).find((b) => b.type === 'evobot_program').id);

module.exports = { dragBlock, programBlockId };
