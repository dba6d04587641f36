'use strict';
const { astToWorkspace, workspaceToAst, BlocksError } = require('../../blocks/convert');
const { parse, print } = require('../../lang');
const { randomProgram } = require('../../lang/testing/random-ast');
const { examplePrograms, bare } = require('./helpers');

const RANDOM_PROGRAMS = 300;

describe('AST → workspace → AST', () => {
  const examples = examplePrograms();

  test('there are examples to convert', () => {
    expect(examples.length).toBeGreaterThanOrEqual(5);
  });

  test.each(examples.map((e) => [e.file, e]))('%s converts both ways to the same program', (_file, { ast }) => {
    const workspace = astToWorkspace(ast);
    const back = workspaceToAst(JSON.parse(JSON.stringify(workspace)));
    expect(bare(back)).toEqual(bare(ast));
    expect(print(back)).toBe(print(ast));
  });

  test(`${RANDOM_PROGRAMS} random programs convert both ways unchanged`, () => {
    for (let seed = 1; seed <= RANDOM_PROGRAMS; seed++) {
      const ast = randomProgram(seed, { maxDepth: 4, maxStatements: 4 });
      const back = workspaceToAst(astToWorkspace(ast));
      if (JSON.stringify(bare(back)) !== JSON.stringify(bare(ast))) {
        expect({ seed, back: bare(back) }).toEqual({ seed, back: bare(ast) });
      }
    }
  });

  test('block ids become node ids, and ids already on the AST are kept', () => {
    const ast = parse('to avoid :angle\n right :angle\nend\nifelse obstacle-ahead? [avoid 45] [forward left 30]');
    const once = workspaceToAst(astToWorkspace(ast));
    const ids = [];
    JSON.stringify(once, (key, value) => { if (key === 'id') ids.push(value); return value; });
    expect(ids.length).toBeGreaterThan(6);
    expect(new Set(ids).size).toBe(ids.length);
    expect(workspaceToAst(astToWorkspace(once))).toEqual(once);
  });

  test('the same program always gives the same workspace JSON', () => {
    const ast = randomProgram(7);
    expect(JSON.stringify(astToWorkspace(ast))).toBe(JSON.stringify(astToWorkspace(ast)));
  });
});

describe('the workspace a program becomes', () => {
  test('a turn without an angle and a turn by an angle are different blocks', () => {
    const { blocks } = astToWorkspace(parse('left right 30')).blocks;
    const first = blocks[0].inputs.DO.block;
    expect(first.type).toBe('evobot_left');
    expect(first.next.block.type).toBe('evobot_right_by');
    expect(first.next.block.inputs.ANGLE.shadow).toMatchObject({ type: 'evobot_angle', fields: { ANGLE: 30 } });
  });

  test('an expression argument sits over the default value, which returns when it is removed', () => {
    const { blocks } = astToWorkspace(parse('left distance')).blocks;
    const input = blocks[0].inputs.DO.block.inputs.ANGLE;
    expect(input.block.type).toBe('evobot_distance');
    expect(input.shadow.type).toBe('evobot_angle');
    delete input.block;
    expect(bare(workspaceToAst({ blocks: { blocks } }).body[0].arg)).toEqual({ type: 'Number', value: 90 });
  });

  test('a NetLogo colour number stays a number; a colour name becomes the swatch dropdown', () => {
    const { blocks } = astToWorkspace(parse('if colour-ahead? 55 [forward] if colour-ahead-red? [back]')).blocks;
    const first = blocks[0].inputs.DO.block;
    expect(first.inputs.COND.block.inputs.COLOUR.block).toMatchObject({ type: 'math_number', fields: { NUM: 55 } });
    expect(first.next.block.inputs.COND.block.inputs.COLOUR.shadow).toMatchObject({ type: 'evobot_colour_pick', fields: { COLOUR: 'red' } });
  });

  test('procedures become definition blocks whose parameters are workspace variables', () => {
    const ws = astToWorkspace(parse('to avoid :angle\n right :angle\nend\navoid 45'));
    const def = ws.blocks.blocks[1];
    expect(def).toMatchObject({ type: 'procedures_defnoreturn', fields: { NAME: 'avoid' } });
    expect(def.extraState.params).toEqual([{ name: 'angle', id: 'var-angle' }]);
    expect(ws.variables).toEqual([{ name: 'angle', id: 'var-angle' }]);
    const call = ws.blocks.blocks[0].inputs.DO.block;
    expect(call).toMatchObject({ type: 'procedures_callnoreturn', extraState: { name: 'avoid', params: ['angle'] } });
  });

  test('top-level stacks are laid out in a column without overlapping', () => {
    const ast = parse('repeat 3 [forward forward left]\nto a\n forward\nend\nto b\n ifelse bumped? [back] [forward]\nend');
    const tops = astToWorkspace(ast).blocks.blocks;
    expect(tops.map((b) => b.x)).toEqual([24, 24, 24]);
    // repeat with three statements inside needs more room than a one-statement procedure
    expect(tops[1].y - tops[0].y).toBeGreaterThan(tops[2].y - tops[1].y);
    expect(tops[2].y - tops[1].y).toBeGreaterThan(100);
  });
});

describe('workspace → AST from blocks a child made', () => {
  const program = (inner, extra = {}) => ({ blocks: { blocks: [{ type: 'evobot_program', id: 'p', inputs: { DO: { block: inner } } }] }, ...extra });

  test('an empty slot is an error naming the block', () => {
    const ws = program({ type: 'evobot_if', id: 'if1', inputs: {} });
    expect(() => workspaceToAst(ws)).toThrow(BlocksError);
    expect(() => workspaceToAst(ws)).toThrow("block 'if1' (evobot_if, 'if'): the COND slot is empty");
  });

  test('two program blocks are an error naming the second', () => {
    const ws = { blocks: { blocks: [{ type: 'evobot_program', id: 'one' }, { type: 'evobot_program', id: 'two' }] } };
    expect(() => workspaceToAst(ws)).toThrow(/block 'two'.*more than one program block/);
  });

  test('blocks outside the language, and blocks in the wrong place, are named', () => {
    expect(() => workspaceToAst(program({ type: 'controls_if', id: 'x' }))).toThrow(/block 'x' \(controls_if\): this block is not part/);
    expect(() => workspaceToAst(program({ type: 'evobot_distance', id: 'd' }))).toThrow(/block 'd'.*must sit in a slot/);
    const inSlot = program({ type: 'evobot_repeat', id: 'r', inputs: { TIMES: { block: { type: 'evobot_beep', id: 'bp' } } } });
    expect(() => workspaceToAst(inSlot)).toThrow(/block 'bp'.*cannot sit in a value slot/);
  });

  test('a variable block whose variable is missing is named', () => {
    const ws = program({ type: 'variables_set', id: 'v', fields: { VAR: { id: 'nope' } }, inputs: { VALUE: { block: { type: 'math_number', fields: { NUM: 1 } } } } });
    expect(() => workspaceToAst(ws)).toThrow(/block 'v'.*variable is missing/);
  });

  test('names typed into blocks are made canonical, and impossible names are refused', () => {
    const def = (name) => ({ blocks: { blocks: [{ type: 'procedures_defnoreturn', id: 'd', fields: { NAME: name } }] } });
    expect(workspaceToAst(def('Go Home')).procedures[0].name).toBe('go-home');
    expect(() => workspaceToAst(def('go [home]'))).toThrow(/block 'd'.*cannot be a procedure name/);
    expect(() => workspaceToAst(def('  '))).toThrow(/has no name/);
    expect(() => workspaceToAst(def('a+b'))).toThrow(/'a\+b' cannot be a procedure name/);
    expect(() => workspaceToAst(def('Forward'))).toThrow(/block 'd'.*'forward' is a built-in word/);
  });

  test('disabled blocks and loose stacks are left out; an empty workspace is an empty program', () => {
    const ws = program({ type: 'evobot_forward', id: 'f', disabledReasons: ['MANUALLY_DISABLED'], next: { block: { type: 'evobot_beep', id: 'b' } } });
    ws.blocks.blocks.push({ type: 'evobot_backward', id: 'loose', x: 400, y: 0 });
    expect(bare(workspaceToAst(ws))).toEqual({ type: 'Program', body: [{ type: 'Action', name: 'beep' }], procedures: [] });
    expect(workspaceToAst({})).toEqual({ type: 'Program', body: [], procedures: [] });
  });

  test('a number field that is not a number is named', () => {
    const ws = program({ type: 'evobot_wait', id: 'w', inputs: { MS: { shadow: { type: 'math_number', id: 'n', fields: { NUM: 'soon' } } } } });
    expect(() => workspaceToAst(ws)).toThrow("block 'n' (math_number, '<number>'): 'soon' is not a number");
  });

  test('something that is not a workspace is refused clearly', () => {
    expect(() => workspaceToAst([])).toThrow(/expected a workspace JSON object/);
    expect(() => workspaceToAst({ blocks: { blocks: 3 } })).toThrow('workspace JSON at blocks.blocks: expected a list of blocks');
  });

  test('a damaged workspace names the JSON path of the first thing wrong', () => {
    const cases = [
      [{ blocks: { blocks: [null] } }, 'at blocks.blocks[0]: expected a block'],
      [program(5), 'at blocks.blocks[0].inputs.DO.block: expected a block'],
      [program({ type: 'evobot_forward', next: { block: 'x' } }), 'at blocks.blocks[0].inputs.DO.block.next.block: expected a block'],
      [program({ type: 'evobot_wait', inputs: { MS: 7 } }), 'at blocks.blocks[0].inputs.DO.block.inputs.MS: expected an input object'],
      [{ variables: 5 }, 'at variables: expected a list of variables'],
      [{ variables: [{ id: 'v' }] }, 'at variables[0]: expected a variable'],
      [{ blocks: { blocks: [{ type: 'evobot_program', inputs: 5 }] } }, 'at blocks.blocks[0].inputs: expected an object'],
    ];
    for (const [workspace, message] of cases) {
      let error;
      try { workspaceToAst(workspace); } catch (err) { error = err; }
      expect([message, error && error.userFacing, error && error.message.includes(message)]).toEqual([message, true, true]);
    }
    const badParams = { blocks: { blocks: [{ type: 'procedures_defnoreturn', id: 'd', fields: { NAME: 'a' }, extraState: { params: [null] } }] } };
    expect(() => workspaceToAst(badParams)).toThrow(/block 'd'.*the parameter has no name/);
    const badCall = program({ type: 'procedures_callnoreturn', id: 'c', extraState: { name: 'a', params: 5 } });
    expect(() => workspaceToAst(badCall)).toThrow(/block 'c'.*params must be a list/);
    const arrayNumber = program({ type: 'evobot_wait', id: 'w', inputs: { MS: { block: { type: 'math_number', id: 'n', fields: { NUM: [1] } } } } });
    expect(() => workspaceToAst(arrayNumber)).toThrow("block 'n' (math_number, '<number>'): '1' is not a number");
  });
});

describe('damaged workspaces never crash the converter', () => {
  const { createRandom } = require('../../lang/testing/random-ast');

  // Every object and array in the JSON, with a way to replace one of its entries.
  function slots(value, out = []) {
    if (value && typeof value === 'object') {
      for (const key of Object.keys(value)) {
        out.push({ parent: value, key });
        slots(value[key], out);
      }
    }
    return out;
  }

  test('random damage gives a result or a user-facing error, never another exception', () => {
    const random = createRandom(99);
    const junk = [null, 5, 'x', [], {}, true, { type: 'nope' }, { type: 'evobot_forward' }, { block: 3 }];
    for (let seed = 1; seed <= 600; seed++) {
      const workspace = astToWorkspace(randomProgram(seed, { maxDepth: 3 }));
      const all = slots(workspace);
      for (let hits = 0; hits < 3; hits++) {
        const { parent, key } = all[Math.floor(random() * all.length)];
        if (random() < 0.3) delete parent[key];
        else parent[key] = junk[Math.floor(random() * junk.length)];
      }
      try {
        workspaceToAst(workspace);
      } catch (err) {
        if (!err.userFacing) throw new Error(`seed ${seed}: ${err.stack}`);
      }
    }
  });
});
