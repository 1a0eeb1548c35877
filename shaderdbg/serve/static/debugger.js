// shaderdbg serve: the debugger over the pinned pixel's run — the stepping engine in the worker
// (api/debug), the page's trace table and source following its stops. Loaded after app.js.
"use strict";

const dbg = { breakpoints: new Map(), watches: [], position: null, seq: 0 };   // breakpoints: line -> condition

async function debugMove(move, extra = {}) {
  if (!state.pixel || !state.trace) {
    $("dbg-status").textContent = "click a pixel of the frame first: its run is what the debugger steps through";
    return;
  }
  const seq = ++dbg.seq;
  const body = { ...request(), x: state.pixel[0], y: state.pixel[1], move, position: dbg.position,
                 breakpoints: [...dbg.breakpoints].map(([line, condition]) => ({ line, condition })),
                 exceptions: [$("dbg-nan").checked && "nan", $("dbg-discard").checked && "discard"].filter(Boolean),
                 watches: dbg.watches, ...extra };
  let stop;
  try {
    stop = await api("api/debug", body);
  } catch (e) {
    if (seq === dbg.seq) $("dbg-status").textContent = "error: " + ((e.doc && e.doc.error) || e.message);
    return;
  }
  if (seq !== dbg.seq) return;
  dbg.position = stop.position;
  showStop(stop);
}

function showStop(stop) {
  goTo(stop.position);                       // the trace table and the source follow the stop
  const top = stop.stack[0];
  showLocals(stop.locals.map((v) => ({ ...v, line: "" })), `of ${top.function}, step ${stop.position + 1}`);
  $("dbg-status").textContent = [`${stop.reason}${stop.description ? ": " + stop.description : ""}`,
                                 ...stop.logs.map((l) => "log: " + l)].join("\n");
  $("dbg-stack").replaceChildren(...stop.stack.map((f, i) => {
    const item = el("li", { className: i === 0 ? "top" : "",
                            textContent: `${f.function}${f.iteration ? ` (iteration ${f.iteration})` : ""} — line ${f.line}` });
    item.dataset.line = f.line;
    item.addEventListener("click", () => {
      for (const row of document.querySelectorAll(".src-line")) row.classList.toggle("frame", row.dataset.line == f.line);
    });
    return item;
  }));
  $("dbg-watches").replaceChildren(...stop.watches.map((w, i) => el("li", { className: w.error ? "error" : "" },
    el("code", { textContent: w.expression }), ` = ${w.error || w.text}`,
    el("button", { type: "button", className: "remove", title: "remove", textContent: "×",
                   onclick: () => { dbg.watches.splice(i, 1); debugMove("goto"); } }))));
  $("dbg-breakpoints").replaceChildren(...stop.breakpoints.map((b) => el("li", { className: b.verified && b.hits ? "" : "never" },
    `line ${b.placed || b.line}${dbg.breakpoints.get(b.line) ? ` if ${dbg.breakpoints.get(b.line)}` : ""}: `,
    b.message || `${b.hits} hit${b.hits === 1 ? "" : "s"} in this run`,
    el("button", { type: "button", className: "remove", title: "remove", textContent: "×",
                   onclick: () => { dbg.breakpoints.delete(b.line); paintBreakpoints(); debugMove("goto"); } }))));
}

function paintBreakpoints() {
  for (const row of document.querySelectorAll(".src-line")) {
    const line = Number(row.dataset.line);
    row.classList.toggle("bp", dbg.breakpoints.has(line));
    row.classList.toggle("bp-condition", Boolean(dbg.breakpoints.get(line)));
  }
}

// the gutter: click a line number for a breakpoint, Shift+click for one with a condition, Alt+click to run there
function gutterClick(event) {
  const no = event.target.closest(".src-line .no");
  if (!no) return;
  const line = Number(no.parentElement.dataset.line);
  if (event.altKey) { debugMove("runToLine", { line }); return; }
  if (event.shiftKey) {
    const condition = prompt(`stop at line ${line} only where (a GLSL condition over its values):`,
                             dbg.breakpoints.get(line) || "");
    if (condition === null) return;
    dbg.breakpoints.set(line, condition.trim() || null);
  } else if (dbg.breakpoints.has(line)) dbg.breakpoints.delete(line);
  else dbg.breakpoints.set(line, null);
  paintBreakpoints();
  if (dbg.position !== null) debugMove("goto");       // the list says at once what each breakpoint finds
}

const KEYS = { "F5": "continue", "Shift+F5": "reverseContinue", "F10": "next", "Shift+F10": "stepBack",
               "F11": "stepIn", "Shift+F11": "stepOut" };

function startDebugger() {
  const buttons = { "dbg-continue": "continue", "dbg-reverse": "reverseContinue", "dbg-next": "next",
                    "dbg-back": "stepBack", "dbg-in": "stepIn", "dbg-out": "stepOut", "dbg-entry": "entry" };
  for (const [id, move] of Object.entries(buttons)) $(id).addEventListener("click", () => debugMove(move));
  $("source").addEventListener("click", gutterClick);
  new MutationObserver(paintBreakpoints).observe($("source"), { childList: true });
  $("dbg-watch-add").addEventListener("keydown", (event) => {
    if (event.key !== "Enter" || !event.target.value.trim()) return;
    dbg.watches.push(event.target.value.trim());
    event.target.value = "";
    if (dbg.position !== null) debugMove("goto");
    else $("dbg-watches").append(el("li", {}, el("code", { textContent: dbg.watches.at(-1) }), " (at the next stop)"));
  });
  document.addEventListener("keydown", (event) => {
    if (event.target.closest("input, select, textarea")) return;
    const move = KEYS[(event.shiftKey ? "Shift+" : "") + event.key];
    if (!move) return;
    event.preventDefault();
    debugMove(move);
  });
  const shown = showTrace;                  // a new pixel, or the same one run again: not started
  showTrace = function (t) {
    shown(t);
    dbg.position = null;
    $("dbg-stack").replaceChildren();
    $("dbg-status").textContent = t ? "F5: run to a breakpoint; F10, F11: step from the start" : "";
  };
}

startDebugger();
