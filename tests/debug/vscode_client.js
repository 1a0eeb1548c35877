// shaderdbg dap driven by VS Code's own test client (@vscode/debugadapter-testsupport's DebugClient).
// Run by test_vscode_client.py: node vscode_client.js EXPECTED.json, with NODE_PATH at the package.
'use strict';
const assert = require('assert');
const fs = require('fs');
const { DebugClient } = require('@vscode/debugadapter-testsupport');

const want = JSON.parse(fs.readFileSync(process.argv[2], 'utf8'));
const L = want.lines;

async function main() {
  const dc = new DebugClient(want.adapter, 'dap', 'shaderdbg');
  dc.defaultTimeout = 20000;
  await dc.start();
  try {
    // a breakpoint in the helper stops once per iteration; the stack shows main's calling line and the iteration
    await dc.hitBreakpoint(want.launch, { path: want.shader, line: L.sq });
    for (let iteration = 1; iteration <= 3; iteration++) {
      if (iteration > 1) {
        await Promise.all([dc.continueRequest({ threadId: 1 }),
                           dc.assertStoppedLocation('breakpoint', { path: want.shader, line: L.sq })]);
      }
      const frames = (await dc.stackTraceRequest({ threadId: 1 })).body.stackFrames;
      assert.deepStrictEqual(frames.map(f => [f.name, f.line]),
                             [['shade', L.sq], [`main (iteration ${iteration})`, L.call]]);
      // the locals equal `trace --json` at that step
      const scopes = (await dc.scopesRequest({ frameId: frames[0].id })).body.scopes;
      const locals = (await dc.variablesRequest({ variablesReference: scopes[0].variablesReference })).body.variables;
      const shown = Object.fromEntries(locals.map(v => [v.name, v.value]));
      assert.deepStrictEqual(shown, want.locals[iteration - 1]);
    }
    // stepBack returns to the previous step: the helper's entry, where x was received
    await Promise.all([dc.stepBackRequest({ threadId: 1 }), dc.assertStoppedLocation('step', { line: L.helper })]);
    await Promise.all([dc.nextRequest({ threadId: 1 }), dc.assertStoppedLocation('step', { line: L.sq })]);
    // evaluate equals inspect EXPR --line L --hit K
    const e = await dc.evaluateRequest({ expression: want.expression, frameId: 1, context: 'repl' });
    assert.strictEqual(e.body.result, want.evaluated);
    // setVariable of a uniform changes the next values as inspect --set does
    const scopes = (await dc.scopesRequest({ frameId: 1 })).body.scopes;
    const uniforms = scopes.find(s => s.name === 'Uniforms').variablesReference;
    // (the stopped event that follows comes in the response's wake: wait for it from before the request)
    const [set] = await Promise.all([
      dc.setVariableRequest({ variablesReference: uniforms, name: 'u_gain', value: want.gain }),
      dc.waitForEvent('stopped')]);
    assert.strictEqual(set.body.value, want.gain_shown);
    await Promise.all([dc.nextRequest({ threadId: 1 }), dc.assertStoppedLocation('step', { line: L.r })]);
    const top = (await dc.scopesRequest({ frameId: 1 })).body.scopes[0].variablesReference;
    const r = (await dc.variablesRequest({ variablesReference: top })).body.variables.find(v => v.name === 'r');
    assert.strictEqual(r.value, want.r_after_set);
    // a conditional breakpoint, from the start of the run
    await dc.setBreakpointsRequest({ source: { path: want.shader }, breakpoints: [{ line: L.r, condition: want.condition }] });
    await Promise.all([dc.reverseContinueRequest({ threadId: 1 }), dc.waitForEvent('stopped')]);
    await Promise.all([dc.continueRequest({ threadId: 1 }), dc.assertStoppedLocation('breakpoint', { line: L.r })]);
    const at = (await dc.stackTraceRequest({ threadId: 1 })).body.stackFrames;
    assert.strictEqual(at[1].name, `main (iteration ${want.condition_iteration})`);
    // "NaN or Inf produced" stops at the normalize of a zero vector
    await dc.setBreakpointsRequest({ source: { path: want.shader }, breakpoints: [] });
    await dc.setExceptionBreakpointsRequest({ filters: ['nan'] });
    await Promise.all([dc.continueRequest({ threadId: 1 }), dc.assertStoppedLocation('exception', { line: L.normalize })]);
  } finally {
    await dc.stop();
  }
}

main().then(() => console.log('ok'), err => { console.error(err.stack || String(err)); process.exit(1); });
