'use strict';
const fs = require('fs');
const os = require('os');
const path = require('path');
const { main } = require('../../cli/main');
const { parse, print } = require('../../lang');
const { textToWorkspace, workspaceToText, tryTextToWorkspace } = require('../../blocks/code-view');

const EXAMPLE = path.join(__dirname, '../../examples/maze3-solution.txt');

async function evobot(args, stdin = '') {
  let out = '';
  let err = '';
  const code = await main(args, {
    stdout: (s) => { out += s; },
    stderr: (s) => { err += s; },
    readStdin: async () => stdin,
  });
  return { code, out, err };
}

describe('evobot blocks / evobot script', () => {
  test('blocks prints the workspace JSON, and script turns it back into the program\'s text', async () => {
    const blocks = await evobot(['blocks', '--program', EXAMPLE, '--json']);
    expect(blocks.code).toBe(0);
    expect(blocks.out.trim().split('\n')).toHaveLength(1);
    const workspace = JSON.parse(blocks.out);
    expect(workspace.blocks.blocks[0].type).toBe('evobot_program');
    const script = await evobot(['script', '--workspace', '-'], blocks.out);
    expect(script.code).toBe(0);
    expect(script.out).toBe(print(parse(fs.readFileSync(EXAMPLE, 'utf8'))));
  });

  test('script --json gives the text and the AST with block ids', async () => {
    const { out } = await evobot(['blocks', '--program', '-'], 'forward left 30');
    const { code, out: json } = await evobot(['script', '--workspace', '-', '--json'], out);
    expect(code).toBe(0);
    const { text, ast } = JSON.parse(json);
    expect(text).toBe('forward\nleft 30\n');
    expect(ast.body.map((n) => n.id)).toEqual(['b2', 'b3']);
  });

  test('blocks --nxc prints NXC with the step budget asked for', async () => {
    const { code, out } = await evobot(['blocks', '--program', EXAMPLE, '--nxc', '--steps', '120']);
    expect(code).toBe(0);
    expect(out).toContain('#define STEP_BUDGET 120\n');
    expect(out).toContain('task main()');
  });

  test('errors name the file and the block, with exit 1; usage errors exit 2', async () => {
    const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'evobot-script-'));
    const file = path.join(dir, 'ws.json');
    fs.writeFileSync(file, JSON.stringify({ blocks: { blocks: [{ type: 'evobot_program', id: 'p', inputs: { DO: { block: { type: 'evobot_repeat', id: 'r7' } } } }] } }));
    const empty = await evobot(['script', '--workspace', file]);
    expect(empty).toMatchObject({ code: 1, out: '' });
    expect(empty.err).toBe(`evobot script: ${file}: block 'r7' (evobot_repeat, 'repeat'): the TIMES slot is empty\n`);
    fs.rmSync(dir, { recursive: true });

    const badJson = await evobot(['script', '--workspace', '-'], '{"blocks": [1,}');
    expect(badJson.code).toBe(1);
    expect(badJson.err).toMatch(/^evobot script: <stdin>: .*not valid JSON/);

    const badProgram = await evobot(['blocks', '--program', '-'], 'ifelse obstacle-ahead? [left');
    expect(badProgram.code).toBe(1);
    expect(badProgram.err).toMatch(/^evobot blocks: <stdin>: line 1, col \d+: expected '\]'/);

    expect((await evobot(['blocks', '--program', '/no/such/file'])).err).toMatch(/cannot read program file '\/no\/such\/file': no such file/);
    expect((await evobot(['script'])).code).toBe(2);
    expect((await evobot(['blocks', '--program', EXAMPLE, '--steps', '9'])).code).toBe(2);
    expect((await evobot(['blocks', '--program', EXAMPLE, '--nxc', '--json'])).code).toBe(2);
  });
});

describe('the text view', () => {
  test('valid text becomes blocks; the blocks become the canonical text', () => {
    const workspace = textToWorkspace('REPEAT 2 [ROBOT::FORWARD]');
    expect(workspaceToText(workspace)).toBe('repeat 2 [ forward ]\n');
  });

  test('rebuilding from text keeps the stacks where the child put them; new ones go below', () => {
    const before = textToWorkspace('forward\nto spin\n left\nend');
    before.blocks.blocks[0].x = 300; // the child dragged the program block
    before.blocks.blocks[0].y = 40;
    before.blocks.blocks[1].x = 20;
    before.blocks.blocks[1].y = 500;
    const after = textToWorkspace('forward right\nto spin\n left left\nend\nto hop\n forward\nend', { placeLike: before });
    const places = after.blocks.blocks.map((b) => [b.type, b.fields && b.fields.NAME, b.x, b.y]);
    expect(places[0]).toEqual(['evobot_program', undefined, 300, 40]);
    expect(places[1]).toEqual(['procedures_defnoreturn', 'spin', 20, 500]);
    expect(places[2][1]).toBe('hop');
    expect(places[2][3]).toBeGreaterThan(500 + 56 * 2);
  });

  test('text with a mistake gives its position instead of blocks', () => {
    const result = tryTextToWorkspace('forward\nrepeat 2 [ forward');
    expect(result.workspace).toBeUndefined();
    expect(result.error).toMatchObject({ line: 2 });
    expect(result.error.message).toMatch(/expected '\]'/);
    expect(tryTextToWorkspace('forward').workspace.blocks.blocks).toHaveLength(1);
  });
});
