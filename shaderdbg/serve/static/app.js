// shaderdbg serve: the page. Talks only to its own server (same origin), with the session's token.
"use strict";

const token = document.querySelector('meta[name="shaderdbg-token"]').content;
const $ = (id) => document.getElementById(id);
const state = { session: null, frame: null, values: null, states: null, pixel: null, trace: null, step: -1,
                renderSeq: 0, traceSeq: 0, rendering: false, pending: false, against: null, againstPixel: null,
                againstSeq: 0, againstKey: null, hazardSeq: 0 };

// A request that finds the render worker dead is sent once more, to the new worker, by the server (which
// pushes what happened: the banner); a second failure, or a hang, comes back as a 503 and is shown as it is.
async function api(path, body) {
  return send(path, body);
}

async function send(path, body) {
  const options = { headers: { "X-ShaderDbg-Token": token } };
  if (body !== undefined) {
    options.method = "POST";
    options.headers["Content-Type"] = "application/json";
    options.body = JSON.stringify(body);
  }
  const response = await fetch(path, options);
  const doc = await response.json();
  if (!response.ok) {
    const err = new Error(doc.error || response.statusText);
    err.doc = doc;
    throw err;
  }
  return doc;
}

function el(tag, props = {}, ...children) {
  const e = document.createElement(tag);
  Object.assign(e, props);
  for (const c of children) e.append(c);
  return e;
}

function banner(text) {
  const b = $("banner");
  b.textContent = text || "";
  b.hidden = !text;
}

// ---- the session: variables, inputs, source ----

async function loadSession() {
  const s = await api("api/session");
  state.session = s;
  $("shader-name").textContent = s.shader;
  $("bar").src = s.colour_bar;
  const chosen = $("variable").value;
  const select = $("variable");
  select.replaceChildren();
  const seen = new Set();
  for (const v of s.variables) {
    if (seen.has(v.name) || v.name.includes("[i]")) continue;
    seen.add(v.name);
    select.append(el("option", { value: v.name, textContent: `${v.name}  (${v.kind}, ${v.type})` }));
  }
  if (chosen && seen.has(chosen)) select.value = chosen;
  else if (s.outputs.length && seen.has(s.outputs[0])) select.value = s.outputs[0];
  if (!$("size").value) $("size").value = s.size.join("x");
  buildInputs(s.inputs);
  showSource(s.source);
}

function buildInputs(inputs) {
  const body = $("inputs").tBodies[0];
  const kept = {};
  for (const row of body.rows) kept[row.dataset.name] = row;
  body.replaceChildren();
  for (const input of inputs) {
    let row = kept[input.name];
    if (!row) {
      row = el("tr");
      row.dataset.name = input.name;
      row.dataset.kind = input.kind;
      const value = el("input", { className: "value", value: input.value, title: input.kind });
      const mode = el("select", { className: "mode" }, el("option", { value: "hold", textContent: "hold" }),
                      el("option", { value: "x", textContent: "across x" }),
                      el("option", { value: "y", textContent: "across y" }));
      const range = el("input", { className: "range", placeholder: "A:B", value: input.vary || input.vary_y });
      mode.value = input.vary ? "x" : input.vary_y ? "y" : "hold";
      if (input.kind === "texture") { mode.disabled = true; range.disabled = true; value.placeholder = "image path"; }
      for (const control of [value, mode, range]) control.addEventListener("change", render);
      const sliders = el("td", { className: "slider-cell" });
      if (input.slider) {
        for (let k = 0; k < input.slider.components; k++) {
          const s = el("input", { type: "range", className: "slider", min: input.slider.min, max: input.slider.max,
                                  step: input.slider.step, title: `${input.name} component ${k}` });
          s.dataset.k = k;
          s.addEventListener("input", () => { slid(row, input, k, s.value); });
          sliders.append(s);
        }
        value.addEventListener("change", () => placeSliders(row));
      }
      row.append(el("td", { textContent: input.name }), el("td", { textContent: input.type }),
                 el("td", {}, value), sliders, el("td", {}, mode), el("td", {}, range));
      placeSliders(row);
    }
    body.append(row);
  }
}

function components(text) {
  return text.replace(/^\s*\w+\(|\)\s*$/g, "").split(",").map((c) => c.trim()).filter((c) => c !== "");
}

function placeSliders(row) {
  const parts = components(row.querySelector(".value").value);
  for (const s of row.querySelectorAll(".slider")) {
    const k = Number(s.dataset.k);
    const v = Number(parts.length === 1 ? parts[0] : parts[k]);
    // a field left empty holds 0 (an input not given is 0), so its slider starts there
    s.value = parts.length && Number.isFinite(v) ? v : Math.min(Math.max(0, Number(s.min)), Number(s.max));
  }
}

// a slider moved: its component of the value field follows, and the frame renders again (throttled)
function slid(row, input, k, v) {
  const field = row.querySelector(".value");
  let parts = components(field.value);
  const count = input.slider.components;
  if (parts.length !== count) parts = Array.from({ length: count }, (_, i) => parts[parts.length === 1 ? 0 : i] || "0");
  parts[k] = String(Number(v));
  field.value = parts.join(", ");
  row.querySelector(".mode").value = "hold";
  scheduleRender();
}

function scheduleRender() {
  if (state.rendering) { state.pending = true; return; }
  state.rendering = true;
  render().finally(() => {
    state.rendering = false;
    if (state.pending) { state.pending = false; scheduleRender(); }
  });
}

function request() {
  const doc = { set: {}, vary: {}, vary_y: {}, textures: {}, size: $("size").value.trim() || null };
  for (const row of $("inputs").tBodies[0].rows) {
    const name = row.dataset.name;
    const value = row.querySelector(".value").value.trim();
    const mode = row.querySelector(".mode").value;
    const range = row.querySelector(".range").value.trim();
    if (row.dataset.kind === "texture") { if (value) doc.textures[name] = value; }
    else if (mode === "x" && range) doc.vary[name] = range;
    else if (mode === "y" && range) doc.vary_y[name] = range;
    else if (value) doc.set[name] = value;
  }
  return doc;
}

function commandLine(doc) {
  const q = (s) => (/^[\w.,:=\/+-]+$/.test(s) ? s : `'${s.replace(/'/g, "'\\''")}'`);
  const parts = ["--shader", q(state.session.shader)];
  if (state.session.scene) parts.push("--scene", q(state.session.scene));
  for (const [k, v] of Object.entries(doc.set)) parts.push("--set", q(`${k}=${v}`));
  for (const [k, v] of Object.entries(doc.vary)) parts.push("--vary", q(`${k}=${v}`));
  for (const [k, v] of Object.entries(doc.vary_y)) parts.push("--vary-y", q(`${k}=${v}`));
  for (const [k, v] of Object.entries(doc.textures)) parts.push("--texture", q(`${k}=${v}`));
  if (doc.size) parts.push("--size", doc.size);
  const lines = [`shaderdbg inspect ${q($("variable").value)} ${parts.join(" ")}`];
  if (state.pixel) lines.push(`shaderdbg trace ${parts.join(" ")} --at ${state.pixel.join(",")}`);
  return lines.join("\n");
}

// ---- the frame ----

async function render() {
  const seq = ++state.renderSeq;
  const output = state.session.outputs[0] || null;
  const variable = $("variable").value;
  // the chosen variable first; the output's colour (a second program) follows
  const doc = { ...request(), variable, component: Number($("component").value || 0),
                colour: variable === output ? output : null };
  $("command").textContent = commandLine(doc);
  let frame;
  try {
    frame = await api("api/frame", doc);
  } catch (e) {
    if (seq === state.renderSeq) { showError(e); state.trace = null; showTrace(null); }   // no stale values
    return;
  }
  if (seq !== state.renderSeq) return;     // a newer render is on its way
  showError(null);
  state.frame = frame;
  const bytes = Uint8Array.from(atob(frame.values), (c) => c.charCodeAt(0));
  state.values = new Float32Array(bytes.buffer);
  state.states = Uint8Array.from(atob(frame.states), (c) => c.charCodeAt(0));
  $("heatmap").src = frame.heatmap;
  $("heatmap-name").textContent = `${frame.variable} (${frame.type})` +
    (frame.components.length > 1 ? ` · ${frame.components[frame.component]}` : "") + " · false colour";
  if (frame.colour) showColour(frame);
  $("range-hi").textContent = frame.range[1] === null ? "" : fmt(frame.range[1]);
  $("range-lo").textContent = frame.range[0] === null ? "no finite values" : fmt(frame.range[0]);
  const component = $("component");
  if (component.options.length !== frame.components.length ||
      [...component.options].some((o, i) => o.textContent !== frame.components[i])) {
    component.replaceChildren(...frame.components.map((n, i) => el("option", { value: i, textContent: n })));
    component.value = frame.component;
  }
  drawMarkers();
  showHover();
  if (output && !frame.colour) {
    api("api/frame", { ...doc, variable: output, component: 0, colour: output })
      .then((c) => { if (seq === state.renderSeq) showColour(c); }, () => {});
  }
  await Promise.all([state.pixel ? traceAt(...state.pixel) : null, renderAgainst(), renderHazards()]);
}

function showColour(frame) {
  $("colour").src = frame.colour;
  $("colour-name").textContent = frame.colour_variable;
}

function fmt(v) {
  return typeof v === "number" ? Number(v.toPrecision(7)).toString() : String(v);
}

function pixelOf(event, size = state.frame.size) {
  const img = event.currentTarget;
  const [w, h] = size;
  const r = img.getBoundingClientRect();
  const x = Math.min(w - 1, Math.max(0, Math.floor((event.clientX - r.left) / r.width * w)));
  const top = Math.min(h - 1, Math.max(0, Math.floor((event.clientY - r.top) / r.height * h)));
  return [x, h - 1 - top];       // GL window coordinates: origin bottom-left
}

function hover(event) {
  if (!state.frame) return;
  state.hovered = pixelOf(event);
  showHover();
}

// the value under the cursor (read again when a render lands, the cursor still)
function showHover() {
  if (!state.hovered || !state.frame) return;
  const [w, h] = state.frame.size;
  const [x, y] = state.hovered;
  if (x >= w || y >= h) return;
  const count = state.frame.components.length;
  const code = state.states[y * w + x];
  const label = state.frame.state_labels[code] || code;
  const value = [];
  for (let k = 0; k < count; k++) value.push(fmt(state.values[(y * w + x) * count + k]));
  $("hover").textContent = `(${x}, ${y}) ${label}: ${state.frame.variable} = ` +
    (label === "ok" || label === "discarded" ? (count > 1 ? `(${value.join(", ")})` : value[0]) : "—") +
    hazardAt(x, y);
}

// ---- a pixel's trace ----

async function traceAt(x, y) {
  const seq = ++state.traceSeq;
  state.pixel = [x, y];
  drawMarkers();
  $("pixel").textContent = `at pixel (${x}, ${y})`;
  $("command").textContent = commandLine({ ...request() });
  let t;
  try {
    t = await api("api/trace", { ...request(), x, y });
  } catch (e) {
    if (seq === state.traceSeq) { showError(e); showTrace(null); }
    return;
  }
  if (seq !== state.traceSeq) return;
  state.trace = t;
  showTrace(t);
}

function showTrace(t) {
  const body = $("trace").tBodies[0];
  body.replaceChildren();
  $("locals").tBodies[0].replaceChildren();
  state.step = -1;
  if (!t) { showInlays({}); $("step-label").textContent = ""; $("trace-note").textContent = ""; return; }
  let fold = null;                  // the folded later iterations of the loop being listed
  t.trace.steps.forEach((s, i) => {
    const row = el("tr", {}, el("td", { textContent: s.step }), el("td", { textContent: s.line }),
                   el("td", { textContent: s.function || "(entry)" }), el("td", { textContent: s.iteration || "" }),
                   el("td", { className: "statement", textContent: s.text }),
                   el("td", { className: `produced kind-${s.kind}`, textContent: t.produced[i] }));
    row.dataset.index = i;
    row.addEventListener("click", () => goTo(i));
    if (!s.iteration) fold = null;
    else if (s.iteration > 1) {
      if (!fold) {              // a loop's second iteration: its later iterations fold behind one row
        const summary = el("tr", { className: "fold" }, el("td", { colSpan: 6 }));
        fold = { summary, rows: [], first: s.iteration, last: s.iteration };
        const group = fold;
        summary.addEventListener("click", () => unfold(group, !group.open));
        body.append(summary);
      }
      fold.rows.push(row);
      fold.last = Math.max(fold.last, s.iteration);
      row.hidden = true;
      row.fold = fold;
      labelFold(fold);
    }
    body.append(row);
  });
  const notes = [`${t.trace.steps.length} steps`, `log: ${t.trace.mechanism}`];
  if (t.trace.discarded) notes.push("the fragment was discarded");
  if (t.trace.overflow) notes.push(`overflow: ${t.trace.overflow} later records did not fit`);
  $("trace-note").textContent = notes.join("; ");
  showLocals(t.locals, "as main returns");
  showInlays(t.hints);
  $("step-label").textContent = `${t.trace.steps.length} steps`;
}

function showLocals(locals, where) {
  $("locals-where").textContent = where;
  $("locals").tBodies[0].replaceChildren(...locals.map((v) => el("tr", {},
    el("td", { textContent: v.name }), el("td", { textContent: v.type || "" }), el("td", { textContent: v.line }),
    el("td", { textContent: v.text }))));
}

function labelFold(group) {
  group.summary.firstChild.textContent = `${group.open ? "▾" : "▸"} iterations ${group.first}–${group.last} ` +
    `(${group.rows.length} steps): click to ${group.open ? "fold" : "show"} them`;
}

function unfold(group, open) {
  group.open = open;
  for (const r of group.rows) r.hidden = !open;
  labelFold(group);
}

function goTo(i) {
  if (!state.trace) return;
  const steps = state.trace.trace.steps;
  if (!steps.length) return;
  state.step = Math.max(0, Math.min(steps.length - 1, i));
  const rows = $("trace").tBodies[0].querySelectorAll("tr[data-index]");
  for (const r of rows) r.classList.remove("current");
  const row = rows[state.step];
  if (row.fold && !row.fold.open) unfold(row.fold, true);     // stepping into a folded iteration shows it
  row.classList.add("current");
  row.scrollIntoView({ block: "nearest" });
  const s = steps[state.step];
  $("step-label").textContent = `step ${s.step} of ${steps.length}: line ${s.line}`;
  for (const line of document.querySelectorAll(".src-line")) line.classList.toggle("current", line.dataset.line == s.line);
  // the locals as they stood after this step: the latest value of each name up to it
  const latest = new Map();
  steps.slice(0, state.step + 1).forEach((st, k) => {
    if (st.kind === "assign" || st.kind === "input") latest.set(st.variable, { name: st.variable, type: st.type,
      line: st.line, text: state.trace.produced[k].replace(/^[^=]*= /, "") });
  });
  showLocals([...latest.values()], `after step ${s.step}`);
}

// ---- the source, with each line's values at the pinned pixel ----

function showSource(text) {
  const box = $("source");
  box.replaceChildren(...text.split("\n").map((line, i) => {
    const row = el("div", { className: "src-line" }, el("span", { className: "no", textContent: i + 1 }), line);
    row.dataset.line = i + 1;
    return row;
  }));
  if (state.trace) showInlays(state.trace.hints);
  markCheckFailure();
}

function showInlays(hints) {
  for (const row of document.querySelectorAll(".src-line")) {
    row.querySelector(".inlay")?.remove();
    const hint = hints[row.dataset.line];
    if (hint) row.append(el("span", { className: "inlay", textContent: "// " + hint }));
  }
}

function showError(e) {
  const box = $("error");
  for (const row of document.querySelectorAll(".src-line.error")) {
    row.classList.remove("error");
    row.querySelector(".error-text")?.remove();
  }
  if (!e) { box.hidden = true; return; }
  const doc = e.doc || {};
  box.textContent = (doc.error || e.message) + (doc.detail ? "\n" + doc.detail : "");
  box.hidden = false;
  if (doc.kind === "WorkerLost") banner(doc.error);
  if (doc.line) {
    const row = document.querySelector(`.src-line[data-line="${doc.line}"]`);
    if (row) {
      row.classList.add("error");
      row.append(el("span", { className: "error-text", textContent: "◀ " + doc.error }));
    }
  }
}

// ---- live: file changes and worker restarts pushed by the server ----

function listen() {
  const scheme = location.protocol === "https:" ? "wss" : "ws";
  const ws = new WebSocket(`${scheme}://${location.host}/ws?token=${encodeURIComponent(token)}`);
  ws.onmessage = async (message) => {
    const event = JSON.parse(message.data);
    if (event.event === "changed") {
      banner(`${event.files.join(", ")} changed: rendered again`);
      const scene = state.session.scene && state.session.scene.split("/").pop();
      if (scene && event.files.includes(scene)) $("inputs").tBodies[0].replaceChildren();  // its values anew
      state.againstKey = null;      // the check runs again on the saved files
      await loadSession();
      await render();
    } else if (event.event === "worker") {
      if (!$("banner").textContent.startsWith(event.message)) banner(event.message);   // not over "sent again"
    }
  };
  ws.onclose = () => setTimeout(listen, 1000);
}

async function upload(event) {
  const file = event.target.files[0];
  if (!file) return;
  const response = await fetch(`api/upload?name=${encodeURIComponent(file.name)}`,
                               { method: "POST", headers: { "X-ShaderDbg-Token": token }, body: file });
  const doc = await response.json();
  if (!response.ok) { showError({ doc, message: doc.error }); return; }
  const texture = [...$("inputs").tBodies[0].rows].find((r) => r.dataset.kind === "texture");
  if (texture) { texture.querySelector(".value").value = doc.path; render(); }
  banner(`uploaded ${file.name} (${doc.bytes} bytes)`);
}

async function start() {
  for (const img of [$("heatmap"), $("colour")]) {
    img.addEventListener("mousemove", hover);
    img.addEventListener("click", (event) => { if (state.frame) traceAt(...pixelOf(event)); });
  }
  for (const img of [$("against-gpu"), $("against-paper"), $("against-error")]) {
    img.addEventListener("mousemove", hoverAgainst);
    img.addEventListener("click", (event) => {
      if (state.against && state.against.step) pinAgainst(...pixelOf(event, state.against.step.size));
    });
  }
  $("against-probe").addEventListener("change", () => { state.againstProbe = $("against-probe").value; renderAgainst(); });
  $("hazards-toggle").addEventListener("change", renderHazards);
  $("variable").addEventListener("change", () => { $("component").value = 0; render(); });
  $("component").addEventListener("change", render);
  $("size").addEventListener("change", render);
  $("prev").addEventListener("click", () => goTo(state.step - 1));
  $("next").addEventListener("click", () => goTo(state.step + 1));
  $("upload").addEventListener("change", upload);
  try {
    await loadSession();
  } catch (e) {
    showError(e);
    return;
  }
  listen();
  await render();
}

start();
