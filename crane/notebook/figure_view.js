// Draws a live figure's scene (crane/figures/scene.py) on a canvas, in the browser.
// The kernel sends what matplotlib would draw, in pixels; this file only paints it:
// paths, markers, text (measured here), legends laid out from matplotlib's paddings.
// Each new scene is painted off screen and then copied in one drawImage, so a student
// never sees half a frame.

const FONT = '"DejaVu Sans", "Bitstream Vera Sans", Verdana, Geneva, "Helvetica Neue", Arial, sans-serif';
const ITALIC = 1, SUB = 2, SUP = 4, BOLD = 8, ACCENT = 16;
// DejaVu Sans: the height of "l" above the baseline and of "p" below it [em], as matplotlib sizes a line
const ASC = 0.76, DESC = 0.24;

function floats(v) {
  if (!v) return new Float32Array(0);
  const buf = v.buffer || v, off = v.byteOffset || 0, len = v.byteLength;
  if (off % 4) return new Float32Array(buf.slice(off, off + len));
  return new Float32Array(buf, off, len / 4);
}

function bytes(v) {
  const buf = v.buffer || v;
  return new Uint8Array(buf, v.byteOffset || 0, v.byteLength);
}

function fontOf(size, flags, weight, style) {
  const px = (flags & (SUB | SUP)) ? 0.7 * size : size;
  const italic = (flags & ITALIC) || style === 'italic' || style === 'oblique' ? 'italic ' : '';
  const bold = (flags & BOLD) || weight === 'bold' || weight === 'heavy' || Number(weight) >= 600 ? 'bold ' : '';
  return `${italic}${bold}${px.toFixed(2)}px ${FONT}`;
}

function lineWidth(ctx, runs, t) {
  let w = 0;
  for (const [text, flags] of runs) {
    if (flags & ACCENT) continue;  // drawn over the glyph before it, no width of its own
    ctx.font = fontOf(t.size, flags, t.weight, t.style);
    w += ctx.measureText(text).width;
  }
  return w;
}

function drawRuns(ctx, runs, x, baseline, t) {
  let glyph = 0, slant = 0;  // the width of the last glyph drawn and its italic lean
  for (const [text, flags] of runs) {
    ctx.font = fontOf(t.size, flags, t.weight, t.style);
    const dy = (flags & SUB) ? 0.22 * t.size : (flags & SUP) ? -0.36 * t.size : 0;
    if (flags & ACCENT) {
      const w = ctx.measureText(text).width;
      ctx.fillText(text, x - glyph / 2 - w / 2 + slant, baseline + dy - 0.05 * t.size);
      continue;
    }
    ctx.fillText(text, x, baseline + dy);
    const width = ctx.measureText(text).width;
    glyph = text.length > 1 ? ctx.measureText(text[text.length - 1]).width : width;
    slant = (flags & ITALIC) ? 0.1 * t.size : 0;
    x += width;
  }
}

// A block of text: its size and where its lines go, in its own frame (top left 0, 0).
function layoutText(ctx, t) {
  const lh = (t.spacing || 1.2) * t.size;
  const widths = t.lines.map(runs => lineWidth(ctx, runs, t));
  const w = Math.max(0, ...widths);
  const h = (t.lines.length - 1) * lh + (ASC + DESC) * t.size;
  return {w, h, lh, widths};
}

function anchorIn(box, ha, va, size, lines, lh) {
  const ax = ha === 'left' ? box.x0 : ha === 'right' ? box.x1 : (box.x0 + box.x1) / 2;
  let ay;
  if (va === 'top') ay = box.y0;
  else if (va === 'bottom') ay = box.y1;
  else if (va === 'baseline') ay = box.y0 + ASC * size + (lines - 1) * lh;
  else if (va === 'center_baseline') ay = box.y0 + (ASC - 0.365) * size;
  else ay = (box.y0 + box.y1) / 2;
  return [ax, ay];
}

function rotate(x, y, c, s) { return [x * c + y * s, -x * s + y * c]; }

// Paints a text item; returns its bounding box on the canvas [x0, y0, x1, y1].
function drawText(ctx, t) {
  const {w, h, lh, widths} = layoutText(ctx, t);
  const rad = (t.rot || 0) * Math.PI / 180, c = Math.cos(rad), s = Math.sin(rad);
  const local = {x0: 0, y0: 0, x1: w, y1: h};
  let ox, oy;  // where the frame's origin goes on the canvas
  if (t.mode === 'anchor' || !t.rot) {
    const [ax, ay] = anchorIn(local, t.ha, t.va, t.size, t.lines.length, lh);
    const [rx, ry] = rotate(ax, ay, c, s);
    ox = t.x - rx; oy = t.y - ry;
  } else {  // rotate first, then align the rotated box (matplotlib's default rotation mode)
    const pts = [[0, 0], [w, 0], [w, h], [0, h]].map(([x, y]) => rotate(x, y, c, s));
    const xs = pts.map(p => p[0]), ys = pts.map(p => p[1]);
    const box = {x0: Math.min(...xs), x1: Math.max(...xs), y0: Math.min(...ys), y1: Math.max(...ys)};
    const [ax, ay] = anchorIn(box, t.ha, t.va === 'baseline' || t.va === 'center_baseline' ? 'center' : t.va,
                              t.size, 1, lh);
    ox = t.x - ax; oy = t.y - ay;
  }
  ctx.save();
  if (t.clip) { ctx.beginPath(); ctx.rect(...t.clip); ctx.clip(); }
  ctx.translate(ox, oy);
  ctx.rotate(-rad);
  if (t.box) {
    const pad = t.box.pad * t.size;
    ctx.beginPath();
    roundRect(ctx, -pad, -pad, w + 2 * pad, h + 2 * pad, t.box.round ? Math.min(pad, 0.3 * t.size) : 0);
    if (t.box.fill) { ctx.fillStyle = t.box.fill; ctx.fill(); }
    if (t.box.stroke && t.box.lw) { ctx.strokeStyle = t.box.stroke; ctx.lineWidth = t.box.lw; ctx.stroke(); }
  }
  ctx.fillStyle = t.color || '#000';
  ctx.textBaseline = 'alphabetic';
  ctx.textAlign = 'left';
  const align = t.ma || t.ha;
  t.lines.forEach((runs, k) => {
    const dx = align === 'center' ? (w - widths[k]) / 2 : align === 'right' ? w - widths[k] : 0;
    drawRuns(ctx, runs, dx, ASC * t.size + k * lh, t);
  });
  ctx.restore();
  const corners = [[0, 0], [w, 0], [w, h], [0, h]].map(([x, y]) => {
    const [rx, ry] = rotate(x, y, c, s);
    return [ox + rx, oy + ry];
  });
  const xs = corners.map(p => p[0]), ys = corners.map(p => p[1]);
  return [Math.min(...xs), Math.min(...ys), Math.max(...xs), Math.max(...ys)];
}

function roundRect(ctx, x, y, w, h, r) {
  if (!r) { ctx.rect(x, y, w, h); return; }
  ctx.moveTo(x + r, y);
  ctx.arcTo(x + w, y, x + w, y + h, r);
  ctx.arcTo(x + w, y + h, x, y + h, r);
  ctx.arcTo(x, y + h, x, y, r);
  ctx.arcTo(x, y, x + w, y, r);
  ctx.closePath();
}

const CAPS = {butt: 'butt', round: 'round', projecting: 'square'};

function stroke(ctx, item) {
  ctx.strokeStyle = item.stroke;
  ctx.lineWidth = item.lw;
  ctx.setLineDash(item.dash || []);
  ctx.lineCap = CAPS[item.cap] || 'butt';
  ctx.lineJoin = item.join === 'miter' ? 'miter' : item.join === 'bevel' ? 'bevel' : 'round';
  ctx.stroke();
}

function tracePolyline(ctx, xy, from, to) {
  let pen = false;
  for (let i = from; i < to; i++) {
    const x = xy[2 * i], y = xy[2 * i + 1];
    if (!Number.isFinite(x) || !Number.isFinite(y)) { pen = false; continue; }
    if (pen) ctx.lineTo(x, y); else { ctx.moveTo(x, y); pen = true; }
  }
}

function withClip(ctx, clip, paint) {
  ctx.save();
  if (clip) { ctx.beginPath(); ctx.rect(...clip); ctx.clip(); }
  paint();
  ctx.restore();
}

function drawPath(ctx, item) {
  const xy = floats(item.xy);
  withClip(ctx, item.clip, () => {
    ctx.beginPath();
    tracePolyline(ctx, xy, 0, xy.length / 2);
    stroke(ctx, item);
  });
}

function drawPoly(ctx, item) {
  const xy = floats(item.xy), n = xy.length / 2, starts = item.starts;
  withClip(ctx, item.clip, () => {
    ctx.beginPath();
    starts.forEach((start, k) => tracePolyline(ctx, xy, start, k + 1 < starts.length ? starts[k + 1] : n));
    if (item.fill) { ctx.fillStyle = item.fill; ctx.fill(); }
    if (item.stroke) stroke(ctx, item);
  });
}

// One marker of matplotlib's shapes at (x, y), size [px] as matplotlib's markersize.
function traceMarker(ctx, m, x, y, size) {
  const r = size / 2;
  const poly = pts => { pts.forEach(([px, py], k) => k ? ctx.lineTo(x + px, y + py) : ctx.moveTo(x + px, y + py)); ctx.closePath(); };
  switch (m) {
    case 'o': ctx.moveTo(x + r, y); ctx.arc(x, y, r, 0, 2 * Math.PI); return true;
    case '.': ctx.moveTo(x + r / 2, y); ctx.arc(x, y, r / 2, 0, 2 * Math.PI); return true;
    case 's': poly([[-r, -r], [r, -r], [r, r], [-r, r]]); return true;
    case 'D': poly([[0, -r * 1.414], [r * 1.414, 0], [0, r * 1.414], [-r * 1.414, 0]]); return true;
    case 'd': poly([[0, -r * 1.414], [r * 0.85, 0], [0, r * 1.414], [-r * 0.85, 0]]); return true;
    case 'v': poly([[-r, -r], [r, -r], [0, r]]); return true;
    case '^': poly([[-r, r], [r, r], [0, -r]]); return true;
    case '<': poly([[r, -r], [r, r], [-r, 0]]); return true;
    case '>': poly([[-r, -r], [-r, r], [r, 0]]); return true;
    case 'p': case 'h': case '*': case 'P': case 'X': case '8': {
      const k = m === 'p' ? 5 : m === '*' ? 10 : m === '8' ? 8 : 6, pts = [];
      for (let i = 0; i < k; i++) {
        const a = -Math.PI / 2 + 2 * Math.PI * i / k, rr = m === '*' && i % 2 ? r * 0.4 : r;
        pts.push([rr * Math.cos(a), rr * Math.sin(a)]);
      }
      poly(pts); return true;
    }
    case 'x': ctx.moveTo(x - r, y - r); ctx.lineTo(x + r, y + r); ctx.moveTo(x - r, y + r); ctx.lineTo(x + r, y - r); return false;
    case '+': ctx.moveTo(x - r, y); ctx.lineTo(x + r, y); ctx.moveTo(x, y - r); ctx.lineTo(x, y + r); return false;
    case '|': ctx.moveTo(x, y - r); ctx.lineTo(x, y + r); return false;
    case '_': ctx.moveTo(x - r, y); ctx.lineTo(x + r, y); return false;
    // matplotlib's tick markers TICKLEFT, TICKRIGHT, TICKUP, TICKDOWN: a stroke of length size from the point
    case '0': ctx.moveTo(x, y); ctx.lineTo(x - size, y); return false;
    case '1': ctx.moveTo(x, y); ctx.lineTo(x + size, y); return false;
    case '2': ctx.moveTo(x, y); ctx.lineTo(x, y - size); return false;
    case '3': ctx.moveTo(x, y); ctx.lineTo(x, y + size); return false;
    default: ctx.moveTo(x + r, y); ctx.arc(x, y, r, 0, 2 * Math.PI); return true;
  }
}

function drawMarkers(ctx, item) {
  const xy = floats(item.xy);
  withClip(ctx, item.clip, () => {
    for (let i = 0; i < xy.length / 2; i++) {
      const x = xy[2 * i], y = xy[2 * i + 1];
      if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
      paintMarker(ctx, item.marker, x, y, item.size, item.fill, item.stroke, item.lw);
    }
  });
}

function paintMarker(ctx, marker, x, y, size, fill, strokeColor, lw) {
  ctx.beginPath();
  const closed = traceMarker(ctx, marker, x, y, size);
  if (closed && fill) { ctx.fillStyle = fill; ctx.fill(); }
  if (strokeColor && lw > 0) {
    ctx.setLineDash([]);
    ctx.strokeStyle = strokeColor;
    ctx.lineWidth = lw;
    ctx.lineCap = 'butt';
    ctx.lineJoin = 'miter';
    ctx.stroke();
  } else if (!closed && fill) {
    ctx.strokeStyle = fill; ctx.lineWidth = 1; ctx.stroke();
  }
}

function drawQuads(ctx, item) {
  const xy = floats(item.xy), rgba = bytes(item.rgba), nx = item.nx, ny = item.ny;
  withClip(ctx, item.clip, () => {
    ctx.lineWidth = 0.6;
    ctx.setLineDash([]);
    for (let j = 0; j < ny; j++) {
      for (let i = 0; i < nx; i++) {
        const c = 4 * (j * nx + i);
        if (!rgba[c + 3]) continue;
        const color = `rgba(${rgba[c]},${rgba[c + 1]},${rgba[c + 2]},${rgba[c + 3] / 255})`;
        const a = j * (nx + 1) + i, b = a + 1, d = a + nx + 1, e = d + 1;
        ctx.beginPath();
        ctx.moveTo(xy[2 * a], xy[2 * a + 1]);
        ctx.lineTo(xy[2 * b], xy[2 * b + 1]);
        ctx.lineTo(xy[2 * e], xy[2 * e + 1]);
        ctx.lineTo(xy[2 * d], xy[2 * d + 1]);
        ctx.closePath();
        ctx.fillStyle = color; ctx.strokeStyle = color;  // the stroke closes the seams between cells
        ctx.fill(); ctx.stroke();
      }
    }
  });
}

// A legend laid out as matplotlib does (its paddings are in font sizes), at its location code.
function drawLegend(ctx, item) {
  // paddings in the legend's font size, texts in their own (raised on the lecture page)
  const fs = item.size, t = {size: item.text_size || fs, weight: 'normal', style: 'normal', spacing: 1.2};
  const tt = {...t, size: item.title_size || t.size};
  const entries = item.entries;
  if (!entries.length) return null;
  const ncols = Math.max(1, Math.min(item.ncols || 1, entries.length));
  const perCol = Math.ceil(entries.length / ncols);
  const cols = [];
  for (let k = 0; k < ncols; k++) cols.push(entries.slice(k * perCol, (k + 1) * perCol));
  const textH = e => layoutText(ctx, {...t, lines: e.lines}).h;
  const rowH = e => Math.max(textH(e), item.handleheight * fs);
  const colW = cols.map(col => item.handlelength * fs + item.handletextpad * fs
                                + Math.max(...col.map(e => layoutText(ctx, {...t, lines: e.lines}).w)));
  const colH = cols.map(col => col.reduce((s, e) => s + rowH(e), 0) + (col.length - 1) * item.labelspacing * fs);
  let titleBox = null;
  if (item.title) titleBox = layoutText(ctx, {...tt, lines: item.title});
  const innerW = Math.max(colW.reduce((a, b) => a + b, 0) + (ncols - 1) * item.columnspacing * fs,
                          titleBox ? titleBox.w : 0);
  const innerH = Math.max(...colH) + (titleBox ? titleBox.h + item.labelspacing * fs : 0);
  const pad = item.borderpad * fs, W = innerW + 2 * pad, H = innerH + 2 * pad;
  const [ax, ay, aw, ah] = item.anchor, gap = item.borderaxespad * fs;
  const loc = item.loc || 1;
  const right = [1, 4, 5, 7].includes(loc), left = [2, 3, 6].includes(loc);
  const upper = [1, 2, 9].includes(loc), lower = [3, 4, 8].includes(loc);
  const x = right ? ax + aw - gap - W : left ? ax + gap : ax + aw / 2 - W / 2;
  const y = upper ? ay + gap : lower ? ay + ah - gap - H : ay + ah / 2 - H / 2;
  if (item.frame) {
    ctx.beginPath();
    roundRect(ctx, x, y, W, H, 0.2 * fs);
    if (item.frame.fill) { ctx.fillStyle = item.frame.fill; ctx.fill(); }
    if (item.frame.stroke && item.frame.lw) {
      ctx.setLineDash([]); ctx.strokeStyle = item.frame.stroke; ctx.lineWidth = item.frame.lw; ctx.stroke();
    }
  }
  let top = y + pad;
  if (titleBox) {
    drawText(ctx, {...tt, lines: item.title, x: x + W / 2, y: top, ha: 'center', va: 'top', color: '#000'});
    top += titleBox.h + item.labelspacing * fs;
  }
  let cx = x + pad;
  cols.forEach((col, k) => {
    let cy = top;
    for (const e of col) {
      const h = rowH(e), mid = cy + h / 2, hx = cx, hw = item.handlelength * fs;
      if (e.line) {
        const l = e.line;
        if (l.stroke && l.lw > 0) {
          ctx.beginPath(); ctx.moveTo(hx, mid); ctx.lineTo(hx + hw, mid);
          stroke(ctx, {stroke: l.stroke, lw: l.lw, dash: l.dash, cap: 'butt', join: 'round'});
        }
        if (l.marker) paintMarker(ctx, l.marker, hx + hw / 2, mid, l.size, l.fill, l.mstroke, l.mlw);
      } else if (e.patch) {
        const ph = 0.7 * fs;
        ctx.beginPath(); ctx.rect(hx, mid - ph / 2, hw, ph);
        if (e.patch.fill) { ctx.fillStyle = e.patch.fill; ctx.fill(); }
        if (e.patch.stroke && e.patch.lw) {
          ctx.setLineDash([]); ctx.strokeStyle = e.patch.stroke; ctx.lineWidth = e.patch.lw; ctx.stroke();
        }
      }
      drawText(ctx, {...t, lines: e.lines, x: hx + hw + item.handletextpad * fs, y: mid, ha: 'left', va: 'center',
                     color: e.color || '#000'});
      cy += h + item.labelspacing * fs;
    }
    cx += colW[k] + item.columnspacing * fs;
  });
  return [x, y, x + W, y + H];
}

// An artist the kernel could not translate, drawn there by Matplotlib: RGBA pixels at (x, y).
function drawImage(ctx, item) {
  const px = bytes(item.rgba);
  if (!(item.w > 0 && item.h > 0) || px.length !== 4 * item.w * item.h) return false;
  const tile = document.createElement('canvas');
  tile.width = item.w; tile.height = item.h;
  tile.getContext('2d').putImageData(new ImageData(new Uint8ClampedArray(px), item.w, item.h), 0, 0);
  ctx.drawImage(tile, item.x, item.y, item.w, item.h);  // blended over what is below, as Agg does
  return true;
}

function placeBeyond(item, groups) {
  const g = groups[item.beyond.group], pad = item.beyond.pad;
  const t = {...item};
  if (item.beyond.side === 'bottom') t.y = Math.max(item.y, g ? g[3] : -Infinity) + pad;
  else if (item.beyond.side === 'top') t.y = Math.min(item.y, g ? g[1] : Infinity) - pad;
  else if (item.beyond.side === 'left') t.x = Math.min(item.x, g ? g[0] : Infinity) - pad;
  else t.x = Math.max(item.x, g ? g[2] : -Infinity) + pad;
  return t;
}

function paint(ctx, scene) {
  const groups = {}, texts = [], unknown = [];
  ctx.clearRect(0, 0, scene.width, scene.height);
  for (const item of scene.items) {
    switch (item.k) {
      case 'path': drawPath(ctx, item); break;
      case 'poly': drawPoly(ctx, item); break;
      case 'markers': drawMarkers(ctx, item); break;
      case 'quads': drawQuads(ctx, item); break;
      case 'image': if (!drawImage(ctx, item)) unknown.push('image of the wrong size'); break;
      case 'legend': {
        drawLegend(ctx, item);
        for (const e of item.entries) texts.push(e.lines.map(r => r.map(x => x[0]).join('')).join(' '));
        break;
      }
      case 'text': {
        const t = item.beyond ? placeBeyond(item, groups) : item;
        const box = drawText(ctx, t);
        if (item.group !== undefined) {
          const g = groups[item.group];
          groups[item.group] = g ? [Math.min(g[0], box[0]), Math.min(g[1], box[1]),
                                    Math.max(g[2], box[2]), Math.max(g[3], box[3])] : box;
        }
        texts.push(item.lines.map(r => r.map(x => x[0]).join('')).join(' '));
        break;
      }
      default: unknown.push(String(item.k));  // a kernel newer than this view: named, not lost in silence
    }
  }
  return {texts, unknown};
}

// The arrays of a message's items: {"$buffer": k} -> the k-th binary buffer.
function unpack(items, buffers) {
  for (const item of items) {
    for (const key of ['xy', 'rgba']) {
      const ref = item[key];
      if (ref && ref.$buffer !== undefined) item[key] = buffers[ref.$buffer];
    }
  }
  return items;
}

function render({model, el}) {
  const box = document.createElement('div');
  box.className = 'crane-figure';
  const canvas = document.createElement('canvas');
  canvas.setAttribute('role', 'img');
  box.appendChild(canvas);
  box.style.position = 'relative';
  let scale = 1;  // CSS pixels per scene pixel (model 'fit': the lecture page)
  const note = document.createElement('div');
  note.className = 'crane-figure-note';
  note.style.cssText = `font: 12px ${FONT}; line-height: 1.3; color: #8a4b00; margin: 2px 0; white-space: normal;`;
  box.appendChild(note);
  el.appendChild(box);
  const nav = navigation(model, box, el, canvas, () => scene, () => scale);  // its buttons under the figure's box
  let unknownNote = '';
  function showNote() {
    const text = [model.get('notice') || '', unknownNote].filter(Boolean).join(' ');
    note.textContent = text;
    note.style.display = text ? 'block' : 'none';
  }
  const off = document.createElement('canvas');
  let frames = 0, scene = model.get('first_scene'), pending = null;

  // The lecture page ('fit'): as wide as the output area, keeping the aspect, and no taller than
  // the screen leaves below the controls above the figure; the height never makes it smaller than
  // its own size (its text would fall below the page's), the width does (else it is cut off).
  function fitScale(w, h) {
    if (!model.get('fit') || !el.isConnected) return 1;
    const out = el.closest('.jp-OutputArea-output') || el.parentElement;
    const width = out ? out.clientWidth - 8 : w;
    let above = 0;
    for (let n = el.previousElementSibling; n; n = n.previousElementSibling) above += n.offsetHeight;
    const tools = 34;  // the zoom bar and the note under the figure
    const sx = width / w, sy = (window.innerHeight - above - tools - 16) / h;
    const s = Math.min(sx, Math.max(1, sy));
    return s > 0.2 && Number.isFinite(s) ? Math.round(s * 1000) / 1000 : 1;
  }

  function draw() {
    if (!scene || !scene.items) return;
    const dpr = window.devicePixelRatio || 1;
    const w = Math.round(scene.width), h = Math.round(scene.height);
    scale = fitScale(w, h);
    const cw = Math.round(w * scale), ch = Math.round(h * scale);
    for (const c of [canvas, off]) {
      if (c.width !== Math.round(cw * dpr) || c.height !== Math.round(ch * dpr)) {
        c.width = Math.round(cw * dpr); c.height = Math.round(ch * dpr);
      }
    }
    canvas.style.width = `${cw}px`; canvas.style.height = `${ch}px`;
    box.style.width = `${cw}px`;
    box.dataset.scale = String(scale);  // CSS pixels per pixel of the figure
    box.dataset.sceneWidth = String(w);
    const start = performance.now();
    const octx = off.getContext('2d');
    octx.setTransform(dpr * scale, 0, 0, dpr * scale, 0, 0);
    const {texts, unknown} = paint(octx, scene);
    const seen = unknown.length ? `Not drawn by this view (reload the page): ${[...new Set(unknown)].join(', ')}.` : '';
    if (seen !== unknownNote) { unknownNote = seen; showNote(); }
    frames += 1;
    // what the figure says, for screen readers and for the tests that read it
    canvas.setAttribute('aria-label', texts.join(' | '));
    box.dataset.frames = String(frames);
    box.dataset.frame = String(scene.frame);
    box.dataset.paintMs = (performance.now() - start).toFixed(1);
    box.dataset.kernelMs = Number(scene.kernel_ms || 0).toFixed(1);
    box.dataset.values = JSON.stringify(scene.values || []);  // the sliders' values it was computed for
    box.__craneScene = scene;  // what is painted, for the tests that read the figure
    const ctx = canvas.getContext('2d');
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    ctx.drawImage(off, 0, 0);
  }

  // paint at once; a second message within the same display frame waits for the next one
  let last = -Infinity;
  function schedule() {
    const now = performance.now();
    if (now - last > 12 && pending === null) { last = now; draw(); return; }
    if (pending === null) pending = requestAnimationFrame(() => { pending = null; last = performance.now(); draw(); });
  }

  function onMessage(msg, buffers) {
    if (!msg || !msg.kind) return;
    box.dataset.received = performance.now().toFixed(1);  // when the last scene came (a benchmark reads it)
    if (msg.kind === 'full') {
      scene = {frame: msg.frame, width: msg.width, height: msg.height, kernel_ms: msg.kernel_ms,
               values: msg.values, axes: msg.axes, items: unpack(msg.items, buffers)};
    } else if (msg.kind === 'patch') {
      if (!scene || scene.frame !== msg.base || scene.items.length !== msg.base_n || !Array.isArray(msg.src)) {
        model.send({kind: 'resend'});  // missed a frame: ask for all of it
        return;
      }
      // item j: the base's item src[j], or the next one sent (FigureView.show)
      const sent = unpack(msg.items, buffers), base = scene.items;
      let next = 0;
      const items = msg.src.map(k => (k >= 0 ? base[k] : sent[next++]));
      scene = {...scene, frame: msg.frame, kernel_ms: msg.kernel_ms, values: msg.values, axes: msg.axes || scene.axes,
               items};
    } else {
      return;
    }
    schedule();
  }

  model.on('msg:custom', onMessage);
  model.on('change:notice', showNote);
  showNote();
  // a fitted figure follows its output area's width (a window resized, a page laid out later)
  let resized = null;
  const onResize = () => {
    if (!model.get('fit') || !scene) return;
    const w = Math.round(scene.width), h = Math.round(scene.height);
    if (Math.abs(fitScale(w, h) - scale) > 0.002) schedule();
  };
  if (typeof ResizeObserver !== 'undefined') {  // the view's own element: laid out once it is on the page
    resized = new ResizeObserver(onResize);
    resized.observe(el);
  }
  window.addEventListener('resize', onResize);
  model.on('change:fit', schedule);
  box.__cranePaint = draw;  // for the benchmark of the paint alone
  const unforward = forwardInputs(model);
  draw();
  model.send({kind: 'resend'});  // the figure as it is now, which may be newer than the first scene
  return () => { model.off('msg:custom', onMessage); model.off('change:notice', showNote); model.off('change:fit', schedule);
                 window.removeEventListener('resize', onResize); if (resized) resized.disconnect(); unforward(); nav(); };
}

// Zoom, pan and home, as Matplotlib's toolbar: a button chooses the mode; in "zoom" a rectangle
// dragged over an axes zooms into it, in "pan" a drag moves the view; a double-click (or the
// home button) gives the explorer's own limits back. The kernel sets the limits (so sliders keep
// the zoom and an export shows it) and sends the new scene; this only draws the rectangle.
function navigation(model, box, el, canvas, currentScene, currentScale) {
  const bar = document.createElement('div');
  bar.className = 'crane-figure-tools';
  bar.style.cssText = `font: 12px ${FONT}; line-height: 1.2; display: flex; gap: 4px; margin: 2px 0;`;
  const rect = document.createElement('div');
  rect.style.cssText = 'position: absolute; border: 1px dashed #333; background: rgba(60,120,200,0.12); display: none; pointer-events: none;';
  box.appendChild(rect);
  // under the figure, outside its box: a tool, not part of the picture (nor of its height on screen)
  el.appendChild(bar);
  let mode = '';
  const buttons = {};
  const setMode = m => {
    mode = mode === m ? '' : m;
    box.dataset.mode = mode;
    for (const [k, b] of Object.entries(buttons)) b.style.background = k === mode ? '#cde' : '#f4f4f4';
    canvas.style.cursor = mode === 'zoom' ? 'crosshair' : mode === 'pan' ? 'move' : '';
  };
  const button = (key, text, title, onClick) => {
    const b = document.createElement('button');
    b.type = 'button'; b.textContent = text; b.title = title; b.dataset.tool = key;
    b.style.cssText = 'font: inherit; padding: 1px 8px; border: 1px solid #bbb; border-radius: 3px; background: #f4f4f4; cursor: pointer;';
    b.addEventListener('click', onClick);
    bar.appendChild(b);
    buttons[key] = b;
  };
  button('zoom', '\u2922 zoom', 'Zoom: drag a rectangle over a plot', () => setMode('zoom'));
  button('pan', '\u2725 pan', 'Pan: drag a plot', () => setMode('pan'));
  button('home', '\u2302 home', 'Home: the explorer\'s own view of every plot (or double-click a plot)',
         () => model.send({kind: 'home', axes: -1}));
  delete buttons.home;
  const at = (x, y) => {
    const axes = (currentScene() || {}).axes || [];
    for (let k = axes.length - 1; k >= 0; k--) {
      const a = axes[k];
      if (a && x >= a[0] && x <= a[0] + a[2] && y >= a[1] && y <= a[1] + a[3]) return k;
    }
    return -1;
  };
  // in the scene's pixels (the canvas may be shown scaled: 'fit')
  const point = e => { const r = canvas.getBoundingClientRect(), k = currentScale() || 1;
                       return [(e.clientX - r.left) / k, (e.clientY - r.top) / k]; };
  let drag = null;
  const down = e => {
    if (!mode || e.button !== 0) return;
    const [x, y] = point(e), k = at(x, y);
    if (k < 0) return;
    drag = {k, x, y, lastX: x, lastY: y, sent: 0};
    canvas.setPointerCapture && canvas.setPointerCapture(e.pointerId);
    e.preventDefault();
  };
  const move = e => {
    if (!drag) return;
    const [x, y] = point(e);
    if (mode === 'zoom') {
      const a = currentScene().axes[drag.k];
      const cx = Math.min(Math.max(x, a[0]), a[0] + a[2]), cy = Math.min(Math.max(y, a[1]), a[1] + a[3]);
      const k = currentScale() || 1;
      Object.assign(rect.style, {display: 'block', left: `${k * Math.min(drag.x, cx)}px`, top: `${k * Math.min(drag.y, cy)}px`,
                                 width: `${k * Math.abs(cx - drag.x)}px`, height: `${k * Math.abs(cy - drag.y)}px`});
      drag.cx = cx; drag.cy = cy;
    } else if (performance.now() - drag.sent > 40) {  // the view follows the hand, a message a frame or two
      model.send({kind: 'pan', axes: drag.k, by: [x - drag.lastX, y - drag.lastY]});
      drag.lastX = x; drag.lastY = y; drag.sent = performance.now();
    }
  };
  const up = e => {
    if (!drag) return;
    const [x, y] = point(e);
    if (mode === 'zoom') {
      rect.style.display = 'none';
      const cx = drag.cx === undefined ? x : drag.cx, cy = drag.cy === undefined ? y : drag.cy;
      model.send({kind: 'zoom', axes: drag.k, box: [drag.x, drag.y, cx, cy]});
    } else if (x !== drag.lastX || y !== drag.lastY) {
      model.send({kind: 'pan', axes: drag.k, by: [x - drag.lastX, y - drag.lastY]});
    }
    drag = null;
  };
  const dbl = e => {
    const [x, y] = point(e), k = at(x, y);
    model.send({kind: 'home', axes: k});
  };
  canvas.addEventListener('pointerdown', down);
  canvas.addEventListener('pointermove', move);
  canvas.addEventListener('pointerup', up);
  canvas.addEventListener('dblclick', dbl);
  return () => {
    canvas.removeEventListener('pointerdown', down);
    canvas.removeEventListener('pointermove', move);
    canvas.removeEventListener('pointerup', up);
    canvas.removeEventListener('dblclick', dbl);
  };
}

// The sliders that drive this figure: their values go to the kernel as the hand moves them.
// ipywidgets keeps one message of a slider in flight and sends the next when the kernel has
// answered, so the last value of a drag would wait for the one before; these go at once.
// One view of a figure forwards (several views of one figure would send each value twice).
const FORWARDING = new Set();

function forwardInputs(model) {
  const ids = model.get('inputs') || [], key = ids.join(',');
  if (!ids.length || FORWARDING.has(key) || !model.widget_manager) return () => {};
  FORWARDING.add(key);
  const stops = [];
  let alive = true;
  const sliders = [];
  ids.forEach((id, index) => {
    model.widget_manager.get_model(id).then(slider => {
      if (!alive || !slider) return;
      sliders[index] = slider;
      const send = (_m, value) => model.send({kind: 'input', index, value});
      slider.on('change:value', send);
      stops.push(() => slider.off('change:value', send));
    }).catch(() => {});
  });
  // A number typed into a slider's box outside its range: ipywidgets clips it to the end of the
  // range without a word; the kernel is told, so that the explorer can say so. Read before
  // ipywidgets handles the key (capture phase), from the box as typed.
  const onTyped = async event => {
    if (event.type === 'keydown' && event.key !== 'Enter') return;
    const box = event.target;
    if (!box || !box.classList || !box.classList.contains('widget-readout')) return;
    const value = parseFloat(box.textContent);
    if (!Number.isFinite(value)) return;
    for (let index = 0; index < sliders.length; index++) {
      const slider = sliders[index];
      if (!slider || !slider.views) continue;
      const views = await Promise.all(Object.values(slider.views));
      if (!views.some(v => v && v.el && v.el.contains(box))) continue;
      const log = slider.get('_model_name') === 'FloatLogSliderModel';  // its min and max are exponents
      const low = log ? Math.pow(slider.get('base'), slider.get('min')) : slider.get('min');
      const high = log ? Math.pow(slider.get('base'), slider.get('max')) : slider.get('max');
      if (value > high || value < low) model.send({kind: 'typed', index, value});
      return;
    }
  };
  document.addEventListener('keydown', onTyped, true);
  document.addEventListener('focusout', onTyped, true);
  stops.push(() => { document.removeEventListener('keydown', onTyped, true);
                     document.removeEventListener('focusout', onTyped, true); });
  return () => { alive = false; stops.forEach(stop => stop()); FORWARDING.delete(key); };
}

export default {render};
