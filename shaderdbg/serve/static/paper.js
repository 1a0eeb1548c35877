// shaderdbg serve: the page's overlays and the paper — the pinned pixel's marker, the hazard map, and the
// paper beside the GPU. Loaded before app.js, whose state, helpers and render() these use.
"use strict";

// ---- the pinned pixel's marker, on every frame, kept across renders ----

function placeMarker(img, pixel, size) {
  const m = img.parentElement.querySelector(".marker");
  if (!pixel || !size) { m.hidden = true; return; }
  const [w, h] = size;
  const [x, y] = pixel;
  Object.assign(m.style, { left: `${(x / w) * 100}%`, top: `${((h - 1 - y) / h) * 100}%`,
                           width: `${100 / w}%`, height: `${100 / h}%` });
  m.dataset.x = x;
  m.dataset.y = y;
  m.hidden = false;
}

function drawMarkers() {
  const size = state.frame && state.frame.size;
  for (const id of ["colour", "heatmap"]) placeMarker($(id), state.pixel, size);
  const step = state.against && state.against.step;
  for (const id of ["against-gpu", "against-paper", "against-error"]) {
    placeMarker($(id), step ? state.againstPixel : null, step && step.size);
  }
}

// ---- the hazard map: which pixels hit normalize(0), pow of a negative, NaN… as categories ----

async function renderHazards() {
  const overlay = $("hazard-overlay");
  const seq = ++state.hazardSeq;
  if (!$("hazards-toggle").checked) {
    overlay.hidden = true;
    $("hazard-legend").hidden = true;
    state.hazards = null;
    return;
  }
  let h;
  try {
    h = await api("api/hazards", request());
  } catch (e) {
    if (seq === state.hazardSeq) { $("hazard-summary").textContent = (e.doc && e.doc.error) || e.message; }
    return;
  }
  if (seq !== state.hazardSeq) return;
  state.hazards = { ...h, at: Uint8Array.from(atob(h.categories), (c) => c.charCodeAt(0)) };
  overlay.src = h.overlay;
  overlay.hidden = false;
  $("hazard-summary").textContent = `hazards: ${h.legend.length} of ${h.watched} watched conditions fired` +
    (h.legend.length ? " (a pixel shows the first, in source order, that fired there)" : "");
  $("hazard-legend").querySelector("ul").replaceChildren(...h.legend.map((c) => {
    const li = el("li", {}, el("span", { className: "swatch" }),
                  `line ${c.line}: ${c.text} — ${c.kind} (${c.count} pixels)`);
    li.firstChild.style.background = c.colour;
    li.dataset.category = c.category;
    li.dataset.kind = c.kind;
    return li;
  }));
  $("hazard-legend").hidden = false;
}

function hazardAt(x, y) {
  const h = state.hazards;
  if (!h || !$("hazards-toggle").checked) return "";
  const c = h.at[y * h.size[0] + x];
  const found = h.legend.find((l) => l.category === c);
  return found ? ` · hazard: line ${found.line} ${found.kind}` : " · no hazard";
}

// ---- the paper beside the GPU (--against, or a bundled shader's own paper) ----

async function renderAgainst() {
  if (!state.session.against) return;
  const [probe, hit] = (state.againstProbe || "").split("#");
  const ask = { ...request(), variable: $("variable").value, probe: probe || null, hit: hit ? Number(hit) : null,
                component: Number($("component").value || 0) };
  // a probe scene's view does not follow the page's inputs (a slider's move): asked again only when what it
  // shows changed, or a file did (state.againstKey is cleared then)
  const key = JSON.stringify(probe === "page" ? ask : { ...ask, set: null, vary: null, vary_y: null,
                                                        textures: null, size: null });
  if (key === state.againstKey) return;
  state.againstKey = key;
  const seq = ++state.againstSeq;
  let a;
  try {
    a = await api("api/against", ask);
  } catch (e) {
    if (state.againstKey === key) state.againstKey = null;     // asked again next time
    if (seq === state.againstSeq) {
      $("against").hidden = false;
      $("against-view").hidden = true;
      $("against-note").textContent = (e.doc && e.doc.error) || e.message;
    }
    return;
  }
  if (seq !== state.againstSeq) return;
  state.against = a;
  if (a.step) {
    a.step.arrays = {};
    for (const key of ["gpu", "paper", "error_ulp", "error_abs", "tolerance_abs"]) {
      a.step.arrays[key] = new Float64Array(Uint8Array.from(atob(a.step[key]), (c) => c.charCodeAt(0)).buffer);
    }
    for (const key of ["captured", "compared", "failing"]) {
      a.step.arrays[key] = Uint8Array.from(atob(a.step[key]), (c) => c.charCodeAt(0));
    }
    if (state.againstPixel && (state.againstPixel[0] >= a.step.size[0] || state.againstPixel[1] >= a.step.size[1])) {
      state.againstPixel = null;
    }
  }
  showAgainst(a);
}

function showAgainst(a) {
  const c = a.check;
  $("against").hidden = false;
  $("against-name").textContent = a.against;
  const verdict = $("against-verdict");
  verdict.textContent = c.passed ? `PASS in ${c.probes.length} probe scenes` : "FAIL";
  verdict.className = c.passed ? "pass" : "fail";
  const f = c.first_failure;
  $("against-failure").textContent = f ? `first failing step: ${f.step}` + (f.student ? ` (yours: ${f.student})` : "") +
    (f.line ? ` at line ${f.line}` : "") + (f.probe ? `, probe '${f.probe}'` : "") +
    `: ${f.diagnosis || f.problem || `${f.pixel_count} pixels off the paper`}` : "every step agrees with the paper";
  $("against-failure").className = f ? "fail" : "";
  const shown = a.step ? a.step.variable : null;
  $("steps").tBodies[0].replaceChildren(...c.steps.map((s) => {
    const row = el("tr", {}, el("td", { textContent: s.step }), el("td", { textContent: s.student || "—" }),
                   el("td", { textContent: s.line || "—" }),
                   el("td", { textContent: s.max_error === null ? "—" : `${fmt(s.max_error)} / ${fmt(s.tolerance)}` }),
                   el("td", { className: s.passed ? "pass" : "fail", textContent: s.passed ? "pass" : "FAIL" }));
    row.dataset.step = s.step;
    row.dataset.variable = s.student || s.step;
    if (s.step === shown) row.classList.add("chosen");
    row.addEventListener("click", () => chooseVariable(row.dataset.variable));
    return row;
  }));
  $("mapping").tBodies[0].replaceChildren(...c.mapping.map((m) => el("tr", {},
    el("td", { textContent: m.paper }), el("td", { textContent: m.kind }), el("td", { textContent: m.student || "—" }),
    el("td", { textContent: m.line || "—" }), el("td", { className: m.how, textContent: m.how }))));
  $("against-note").textContent = a.note || "";
  markCheckFailure();
  const step = a.step;
  $("against-view").hidden = !step;
  if (!step) { drawMarkers(); return; }
  const v = step.verdict;
  $("against-caption").textContent = `${step.variable}` + (step.student !== step.variable ? ` (yours: ${step.student})` : "") +
    ` · ${step.components[step.component]} · ` + (step.probe === "page" ? "this page's scene" : `probe '${step.probe}'`) +
    (step.hit ? ` run ${step.hit}` : "") + ": " +
    (v.passed ? "pass" : "FAIL") + ` — each pixel against its own budget (the tolerance is per pixel); ` +
    `the pixel nearest its budget: error ${fmt(v.error_ulp)} ULP (${fmt(v.error_abs)}) of ${fmt(v.tolerance_ulp)} ` +
    `ULP (${fmt(v.tolerance_abs)}); the largest error anywhere ${fmt(v.max_error_ulp)} ULP; ` +
    `${v.failing} of ${v.compared} pixels off`;
  $("against-caption").className = v.passed ? "pass" : "fail";
  const probe = $("against-probe");
  probe.replaceChildren(...step.probes.map((p) => el("option", { value: p.hit ? `${p.probe}#${p.hit}` : p.probe,
    textContent: (p.probe === "page" ? "this page's scene (its inputs, sliders)" : `${p.probe}${p.hit ? ` #${p.hit}` : ""}`) +
      (p.passed === null ? "" : `: ${p.passed ? "pass" : "FAIL"}`) })));
  probe.value = step.hit && step.probe !== "page" ? `${step.probe}#${step.hit}` : step.probe;
  $("against-gpu").src = step.gpu_image;
  $("against-paper").src = step.paper_image;
  $("against-error").src = step.error_image;
  for (const bar of document.querySelectorAll("#against .bar-img")) bar.src = state.session.colour_bar;
  $("against-hi").textContent = step.range[1] === null ? "" : fmt(step.range[1]);
  $("against-lo").textContent = step.range[0] === null ? "no finite values" : fmt(step.range[0]);
  $("error-hi").textContent = step.error_range[1] === null ? "" : fmt(step.error_range[1]);
  $("error-lo").textContent = step.error_range[0] === null ? "nothing compared" : fmt(step.error_range[0]);
  $("against-unit").textContent = `${step.unit} of the operands' magnitude, its own scale`;
  drawMarkers();
  if (state.againstPixel) pinAgainst(...state.againstPixel);
}

function chooseVariable(name) {
  const select = $("variable");
  if (![...select.options].some((o) => o.value === name)) return;
  select.value = name;
  $("component").value = 0;
  render();
}

function againstAt(x, y) {
  const step = state.against.step;
  const [w] = step.size;
  const n = step.components.length;
  const i = y * w + x;
  const vec = (arr) => { const v = []; for (let k = 0; k < n; k++) v.push(arr[i * n + k]); return v; };
  return { x, y, gpu: step.arrays.captured[i] ? vec(step.arrays.gpu) : null, paper: vec(step.arrays.paper),
           error_ulp: step.arrays.error_ulp[i], error_abs: step.arrays.error_abs[i],
           tolerance_abs: step.arrays.tolerance_abs[i], compared: !!step.arrays.compared[i],
           failing: !!step.arrays.failing[i] };
}

function againstText(p) {
  const v = (a) => (a === null ? "—" : a.length > 1 ? `(${a.map(fmt).join(", ")})` : fmt(a[0]));
  return `(${p.x}, ${p.y}) GPU ${v(p.gpu)} · paper ${v(p.paper)} · error ` +
    (p.compared ? `${fmt(p.error_ulp)} ULP (${fmt(p.error_abs)}; tolerance ${fmt(p.tolerance_abs)}) ` +
     (p.failing ? "FAIL" : "ok") : "not compared");
}

function hoverAgainst(event) {
  if (!state.against || !state.against.step) return;
  $("against-hover").textContent = againstText(againstAt(...pixelOf(event, state.against.step.size)));
}

function pinAgainst(x, y) {
  state.againstPixel = [x, y];
  const p = againstAt(x, y);
  const box = $("against-pixel");
  box.textContent = "pinned: " + againstText(p);
  box.dataset.pixel = JSON.stringify(p);
  drawMarkers();
}

function markCheckFailure() {
  for (const row of document.querySelectorAll(".src-line.check-failure")) {
    row.classList.remove("check-failure");
    row.querySelector(".check-text")?.remove();
  }
  const f = state.against && state.against.check.first_failure;
  if (!f || !f.line) return;
  const row = document.querySelector(`.src-line[data-line="${f.line}"]`);
  if (!row) return;
  row.classList.add("check-failure");
  row.append(el("span", { className: "check-text", textContent: `◀ first failing step: ${f.step}` +
    (f.diagnosis ? ` — ${f.diagnosis}` : "") }));
}
