// The tablet's 3D view: EDAN, the objects and the active phase's constraints, in WebGL 1.
//
// The geometry comes once per model from /api/scene (MuJoCo's visible geoms, each fixed to a
// body); every state message then carries the bodies' poses, the TCP target and the
// constraints' line strips (scene.pose, scene.target, scene.lines). A frame is drawn only when
// a state arrives or the view is dragged, never in a free-running loop: the page must not
// take the CPU the control loop needs. Drag to orbit, wheel to zoom, double-click to reset.
"use strict";

const sctcScene = (() => {
  const canvas = document.getElementById("scene");
  const gl = canvas && canvas.getContext("webgl", { antialias: true, preserveDrawingBuffer: true });
  const view = { az: -2.3, el: 0.45, dist: 2.6, showRobot: true };
  let prog = null, geoms = [], sceneId = null, loading = false, pending = false;
  let last = null;  // the last scene state drawn
  const stats = { frames: 0, geoms: 0 };

  // ---------------------------------------------------------------- maths (column-major 4x4)
  function quatMat(q, p) {  // MuJoCo's (w, x, y, z) and a translation
    const [w, x, y, z] = q;
    return [1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y), 0,
            2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x), 0,
            2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y), 0,
            p[0], p[1], p[2], 1];
  }
  function mul(a, b) {
    const o = new Array(16).fill(0);
    for (let c = 0; c < 4; c++)
      for (let r = 0; r < 4; r++)
        for (let k = 0; k < 4; k++) o[c * 4 + r] += a[k * 4 + r] * b[c * 4 + k];
    return o;
  }
  function perspective(fovy, aspect, near, far) {
    const f = 1 / Math.tan(fovy / 2), nf = 1 / (near - far);
    return [f / aspect, 0, 0, 0, 0, f, 0, 0, 0, 0, (far + near) * nf, -1, 0, 0, 2 * far * near * nf, 0];
  }
  function lookAt(eye, at) {  // z up
    const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    const norm = (v) => { const n = Math.hypot(...v) || 1; return v.map((x) => x / n); };
    const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
    const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    const f = norm(sub(at, eye)), s = norm(cross(f, [0, 0, 1])), u = cross(s, f);
    return [s[0], u[0], -f[0], 0, s[1], u[1], -f[1], 0, s[2], u[2], -f[2], 0,
            -dot(s, eye), -dot(u, eye), dot(f, eye), 1];
  }

  // ---------------------------------------------------------------- meshes [m], in the geom's frame
  function boxMesh(h) {
    const P = [], N = [];
    const faces = [[0, 1], [0, -1], [1, 1], [1, -1], [2, 1], [2, -1]];
    for (const [ax, s] of faces) {
      const u = (ax + 1) % 3, v = (ax + 2) % 3;
      const corner = (a, b) => { const p = [0, 0, 0]; p[ax] = s * h[ax]; p[u] = a * h[u]; p[v] = b * h[v]; return p; };
      const quad = s > 0 ? [[-1, -1], [1, -1], [1, 1], [-1, -1], [1, 1], [-1, 1]]
                         : [[-1, -1], [1, 1], [1, -1], [-1, -1], [-1, 1], [1, 1]];
      const n = [0, 0, 0]; n[ax] = s;
      for (const [a, b] of quad) { P.push(...corner(a, b)); N.push(...n); }
    }
    return [P, N];
  }
  function ellipsoidMesh(r, z0 = 0, zFrom = 0, zTo = Math.PI, slices = 20, stacks = 12) {
    // a (part of an) ellipsoid of radii r, shifted by z0 along z: latitudes zFrom..zTo
    const P = [], N = [];
    const pt = (i, j) => {
      const th = zFrom + (zTo - zFrom) * j / stacks, ph = 2 * Math.PI * i / slices;
      const d = [Math.sin(th) * Math.cos(ph), Math.sin(th) * Math.sin(ph), Math.cos(th)];
      const n = [d[0] / r[0], d[1] / r[1], d[2] / r[2]], l = Math.hypot(...n) || 1;
      return [[d[0] * r[0], d[1] * r[1], d[2] * r[2] + z0], n.map((x) => x / l)];
    };
    for (let j = 0; j < stacks; j++)
      for (let i = 0; i < slices; i++) {
        const a = pt(i, j), b = pt(i + 1, j), c = pt(i + 1, j + 1), d = pt(i, j + 1);
        for (const q of [a, c, b, a, d, c]) { P.push(...q[0]); N.push(...q[1]); }
      }
    return [P, N];
  }
  function tubeMesh(r, h, caps, slices = 20) {  // a cylinder's side from -h to h, with flat caps
    const P = [], N = [];
    for (let i = 0; i < slices; i++) {
      const a0 = 2 * Math.PI * i / slices, a1 = 2 * Math.PI * (i + 1) / slices;
      const c0 = [Math.cos(a0), Math.sin(a0)], c1 = [Math.cos(a1), Math.sin(a1)];
      const v = (c, z) => [r * c[0], r * c[1], z];
      for (const [c, z] of [[c0, -h], [c1, -h], [c1, h], [c0, -h], [c1, h], [c0, h]]) {
        P.push(...v(c, z)); N.push(c[0], c[1], 0);
      }
      if (caps) {
        P.push(0, 0, h, ...v(c0, h), ...v(c1, h)); N.push(0, 0, 1, 0, 0, 1, 0, 0, 1);
        P.push(0, 0, -h, ...v(c1, -h), ...v(c0, -h)); N.push(0, 0, -1, 0, 0, -1, 0, 0, -1);
      }
    }
    return [P, N];
  }
  function meshMesh(m) {  // base64 float32 vertices and uint32 triangles, flat normals
    const bytes = (s) => Uint8Array.from(atob(s), (c) => c.charCodeAt(0)).buffer;
    const V = new Float32Array(bytes(m.vert)), F = new Uint32Array(bytes(m.face));
    const P = [], N = [];
    for (let t = 0; t < F.length; t += 3) {
      const p = [0, 1, 2].map((k) => [V[3 * F[t + k]], V[3 * F[t + k] + 1], V[3 * F[t + k] + 2]]);
      const e1 = p[1].map((x, i) => x - p[0][i]), e2 = p[2].map((x, i) => x - p[0][i]);
      const n = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
      const l = Math.hypot(...n) || 1;
      for (const q of p) { P.push(...q); N.push(n[0] / l, n[1] / l, n[2] / l); }
    }
    return [P, N];
  }
  function geomMesh(g, meshes) {
    const s = g.size;
    switch (g.kind) {
      case "box": return boxMesh(s);
      case "sphere": return ellipsoidMesh([s[0], s[0], s[0]]);
      case "ellipsoid": return ellipsoidMesh(s);
      case "cylinder": return tubeMesh(s[0], s[1], true);
      case "capsule": {
        const [P, N] = tubeMesh(s[0], s[1], false);
        for (const [z0, a, b] of [[s[1], 0, Math.PI / 2], [-s[1], Math.PI / 2, Math.PI]]) {
          const [p, n] = ellipsoidMesh([s[0], s[0], s[0]], z0, a, b, 20, 6);
          P.push(...p); N.push(...n);
        }
        return [P, N];
      }
      case "plane": {  // the floor: a size of 0 is infinite, drawn 6 m across
        const hx = s[0] || 6, hy = s[1] || 6;
        return [[-hx, -hy, 0, hx, -hy, 0, hx, hy, 0, -hx, -hy, 0, hx, hy, 0, -hx, hy, 0],
                [0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1]];
      }
      case "mesh": return meshes[String(g.mesh)] ? meshMesh(meshes[String(g.mesh)]) : [[], []];
      default: return [[], []];
    }
  }

  // ---------------------------------------------------------------- GL
  function compile() {
    const vs = `attribute vec3 aPos; attribute vec3 aNrm; uniform mat4 uMVP; uniform mat4 uModel;
      varying vec3 vN; void main() { vN = mat3(uModel) * aNrm; gl_Position = uMVP * vec4(aPos, 1.0); }`;
    const fs = `precision mediump float; varying vec3 vN; uniform vec4 uColor; uniform float uLit;
      void main() { vec3 n = normalize(vN); vec3 l = normalize(vec3(0.4, 0.3, 0.85));
        float d = 0.35 + 0.65 * abs(dot(n, l));
        gl_FragColor = vec4(uColor.rgb * mix(1.0, d, uLit), uColor.a); }`;
    const sh = (type, src) => {
      const s = gl.createShader(type);
      gl.shaderSource(s, src); gl.compileShader(s);
      if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(s));
      return s;
    };
    const p = gl.createProgram();
    gl.attachShader(p, sh(gl.VERTEX_SHADER, vs)); gl.attachShader(p, sh(gl.FRAGMENT_SHADER, fs));
    gl.linkProgram(p);
    const loc = (n) => gl.getUniformLocation(p, n);
    return { p, aPos: gl.getAttribLocation(p, "aPos"), aNrm: gl.getAttribLocation(p, "aNrm"),
             uMVP: loc("uMVP"), uModel: loc("uModel"), uColor: loc("uColor"), uLit: loc("uLit") };
  }
  function buffer(data) {
    const b = gl.createBuffer();
    gl.bindBuffer(gl.ARRAY_BUFFER, b);
    gl.bufferData(gl.ARRAY_BUFFER, new Float32Array(data), gl.STATIC_DRAW);
    return b;
  }
  function build(msg) {
    for (const g of geoms) { gl.deleteBuffer(g.pos); gl.deleteBuffer(g.nrm); }
    geoms = msg.geoms.map((g) => {
      const [P, N] = geomMesh(g, msg.meshes || {});
      return { ...g, pos: buffer(P), nrm: buffer(N), count: P.length / 3,
               local: quatMat(g.quat, g.pos) };
    });
    sceneId = msg.id;
    canvas.dataset.sceneId = String(msg.id);
  }
  const lineBuf = () => (lineBuf.b = lineBuf.b || gl.createBuffer());

  function drawLines(strips, color, mvp, ident) {
    const pts = [];
    for (const s of strips) for (let i = 0; i + 1 < s.length; i++) pts.push(...s[i], ...s[i + 1]);
    if (!pts.length) return;
    gl.bindBuffer(gl.ARRAY_BUFFER, lineBuf());
    gl.bufferData(gl.ARRAY_BUFFER, new Float32Array(pts), gl.DYNAMIC_DRAW);
    gl.vertexAttribPointer(prog.aPos, 3, gl.FLOAT, false, 0, 0);
    gl.disableVertexAttribArray(prog.aNrm);
    gl.vertexAttrib3f(prog.aNrm, 0, 0, 1);
    gl.uniformMatrix4fv(prog.uMVP, false, mvp);
    gl.uniformMatrix4fv(prog.uModel, false, ident);
    gl.uniform1f(prog.uLit, 0);
    gl.uniform4fv(prog.uColor, color);
    gl.drawArrays(gl.LINES, 0, pts.length / 3);
  }

  function draw() {
    pending = false;
    if (!gl || !prog || !last || last.id !== sceneId) return;
    const dpr = Math.min(window.devicePixelRatio || 1, 1.5);
    const w = Math.round(canvas.clientWidth * dpr), h = Math.round(canvas.clientHeight * dpr);
    if (canvas.width !== w || canvas.height !== h) { canvas.width = w; canvas.height = h; }
    gl.viewport(0, 0, w, h);
    gl.clearColor(0.93, 0.95, 0.97, 1);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    gl.enable(gl.DEPTH_TEST);
    gl.useProgram(prog.p);
    // the camera orbits a point above the chair, turning with it
    const ch = last.chair || [0, 0, 0], yaw = ch[2] * Math.PI / 180;
    const at = [ch[0] + 0.45 * Math.cos(yaw), ch[1] + 0.45 * Math.sin(yaw), 0.75];
    const az = yaw + view.az;
    const eye = [at[0] + view.dist * Math.cos(view.el) * Math.cos(az),
                 at[1] + view.dist * Math.cos(view.el) * Math.sin(az),
                 at[2] + view.dist * Math.sin(view.el)];
    const vp = mul(perspective(0.8, w / Math.max(1, h), 0.05, 30), lookAt(eye, at));
    const pose = last.pose || [];
    let n = 0;
    for (const pass of [false, true]) {  // opaque first, then the translucent geoms
      if (pass) { gl.enable(gl.BLEND); gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA); gl.depthMask(false); }
      for (const g of geoms) {
        if ((g.rgba[3] < 0.999) !== pass || (g.robot && !view.showRobot)) continue;
        const r = 7 * g.row;
        if (r + 7 > pose.length) continue;
        const body = quatMat(pose.slice(r + 3, r + 7), pose.slice(r, r + 3));
        const model = mul(body, g.local);
        gl.uniformMatrix4fv(prog.uMVP, false, mul(vp, model));
        gl.uniformMatrix4fv(prog.uModel, false, model);
        gl.uniform4fv(prog.uColor, g.rgba);
        gl.uniform1f(prog.uLit, 1);
        gl.bindBuffer(gl.ARRAY_BUFFER, g.pos);
        gl.enableVertexAttribArray(prog.aPos);
        gl.vertexAttribPointer(prog.aPos, 3, gl.FLOAT, false, 0, 0);
        gl.bindBuffer(gl.ARRAY_BUFFER, g.nrm);
        gl.enableVertexAttribArray(prog.aNrm);
        gl.vertexAttribPointer(prog.aNrm, 3, gl.FLOAT, false, 0, 0);
        gl.drawArrays(gl.TRIANGLES, 0, g.count);
        n++;
      }
    }
    gl.disable(gl.BLEND); gl.depthMask(true);
    const ident = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
    gl.disable(gl.DEPTH_TEST);  // constraints and the target show through what hides them
    drawLines(last.lines || [], [1.0, 0.55, 0.0, 1], vp, ident);
    const T = last.target;
    if (T && T.length === 12) {
      const o = T.slice(9, 12), L = 0.08;
      [[1, 0.1, 0.1], [0.1, 0.7, 0.1], [0.1, 0.3, 0.9]].forEach((c, i) => {
        const tip = [0, 1, 2].map((k) => o[k] + L * T[3 * i + k]);
        drawLines([[o, tip]], [...c, 1], vp, ident);
      });
    }
    stats.frames++; stats.geoms = n;
    canvas.dataset.frames = String(stats.frames);
    canvas.dataset.geoms = String(n);
  }
  function request() {
    if (!pending) { pending = true; requestAnimationFrame(draw); }
  }

  async function load() {
    loading = true;
    try {
      const r = await fetch("/api/scene", { cache: "no-store" });
      const msg = await r.json();
      if (msg && msg.type === "scene") build(msg);
    } catch (e) {
      canvas.dataset.error = String(e);
    } finally {
      loading = false;
    }
    request();
  }

  // ---------------------------------------------------------------- the page's hooks
  function update(scene, chair) {
    if (!gl || !scene) return;
    last = { ...scene, chair };
    if (scene.id !== sceneId && !loading) load();
    else request();
  }
  if (gl) {
    prog = compile();
    let drag = null;
    canvas.addEventListener("pointerdown", (e) => { drag = [e.clientX, e.clientY]; canvas.setPointerCapture(e.pointerId); });
    canvas.addEventListener("pointerup", () => { drag = null; });
    canvas.addEventListener("pointermove", (e) => {
      if (!drag) return;
      view.az -= (e.clientX - drag[0]) * 0.01;
      view.el = Math.max(-0.1, Math.min(1.5, view.el + (e.clientY - drag[1]) * 0.01));
      drag = [e.clientX, e.clientY];
      request();
    });
    canvas.addEventListener("wheel", (e) => {
      view.dist = Math.max(0.6, Math.min(8, view.dist * Math.exp(e.deltaY * 0.001)));
      e.preventDefault(); request();
    }, { passive: false });
    canvas.addEventListener("dblclick", () => { Object.assign(view, { az: -2.3, el: 0.45, dist: 2.6 }); request(); });
  } else if (canvas) {
    canvas.dataset.error = "no WebGL in this browser";
  }
  return {
    update,
    stats,
    showRobot(on) { view.showRobot = !!on; request(); },
    get ready() { return sceneId !== null; },
  };
})();
window.sctcScene = sctcScene;
