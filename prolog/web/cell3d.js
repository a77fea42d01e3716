/*
** cell3d.js: the RVG cell in 3-D -- the table, the parts and the TeachMover.
**
** One renderer for the live page and for micc --html's replay page (see
** docs/web.md, "The renderer").  It needs the global THREE of Debian's
** libjs-three (r111) and THREE.OrbitControls, and computes no kinematics:
** the arm is drawn from the links CALC's forward kinematics give
** (robot_links/2, tm_links_*).  Everything is in the planner's frame, in
** inches: x forward from the base axis, y to the robot's left, z up from
** the table top; toThree() maps it to three.js's y-up frame as
** (x, z, -y), which keeps it right-handed.  A part's top is drawn in its
** colour exactly (MeshBasicMaterial, no lighting), so the pixel at its
** projected top centre is its colour; the sides are the same colour
** darkened, so the boxes read as solids.  The picture is drawn on demand
** (after each change, and when the orbit controls move the camera), into a
** drawing buffer that is kept (preserveDrawingBuffer) for screenshots.
*/
(function (global) {
  'use strict';

  /* Colour names of the world files (attr(P, colour, C)), as RGB 0..255.
  ** A name not here, or no colour, is drawn grey. */
  var COLOURS = {
    red: [210, 35, 35], green: [40, 165, 60], blue: [40, 80, 215],
    yellow: [240, 205, 30], white: [245, 245, 245], black: [30, 30, 30],
    grey: [140, 140, 140], gray: [140, 140, 140], orange: [240, 130, 30],
    purple: [130, 60, 170], brown: [130, 80, 40], pink: [240, 150, 190]
  };
  var UNKNOWN = COLOURS.grey;
  var BACKGROUND = 0x2b3038;     /* around the table */
  var TABLE = [196, 178, 146];   /* the table top, a light wood */
  var STACKS = { clear: [2, -5, 0], collide: [2, 5, 0] };  /* planner.pl */
  var TABLE_X = [-6, 20], TABLE_Y = [-16, 16];              /* inches */
  var SIDE_SHADE = [0.82, 0.7, 0.45];  /* +-x sides, +-y sides, bottom */

  /* The planner's point [x, y, z] as a three.js vector. */
  function toThree(p) {
    return new THREE.Vector3(p[0], p[2], -p[1]);
  }

  /* The RGB of a colour name (case and spaces ignored), grey if unknown. */
  function colourOf(name) {
    if (typeof name !== 'string') return UNKNOWN.slice();
    var c = COLOURS[name.toLowerCase().replace(/\s+/g, '')];
    return (c || UNKNOWN).slice();
  }

  function rgb(c, k) {
    k = k === undefined ? 1 : k;
    return new THREE.Color(c[0] * k / 255, c[1] * k / 255, c[2] * k / 255);
  }

  /* True when this browser can make a WebGL context (asked once; the
  ** probe's context is released at once). */
  var hasGL = null;
  function webgl() {
    if (typeof global.THREE === 'undefined') return false;
    if (hasGL !== null) return hasGL;
    try {
      var c = global.document.createElement('canvas');
      var gl = global.WebGLRenderingContext &&
               (c.getContext('webgl') || c.getContext('experimental-webgl'));
      hasGL = !!gl;
      var lose = gl && gl.getExtension('WEBGL_lose_context');
      if (lose) lose.loseContext();
    } catch (e) {
      hasGL = false;
    }
    return hasGL;
  }

  /* A text label as a sprite whose bottom sits a little above its anchor
  ** on the screen, whatever the view, so it never hides the anchor point.
  ** Height in inches. */
  function label(text, height, colour) {
    var canvas = global.document.createElement('canvas');
    var ctx = canvas.getContext('2d');
    var px = 48;
    ctx.font = 'bold ' + px + 'px sans-serif';
    var w = Math.ceil(ctx.measureText(text).width) + 24;
    canvas.width = w;
    canvas.height = px + 20;
    ctx.font = 'bold ' + px + 'px sans-serif';
    ctx.fillStyle = 'rgba(20,22,26,0.72)';
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    ctx.fillStyle = colour || '#ffffff';
    ctx.textBaseline = 'middle';
    ctx.fillText(text, 12, canvas.height / 2 + 2);
    var tex = new THREE.CanvasTexture(canvas);
    tex.minFilter = THREE.LinearFilter;
    var mat = new THREE.SpriteMaterial({ map: tex, depthWrite: false });
    var s = new THREE.Sprite(mat);
    s.center.set(0.5, -0.35);
    s.scale.set(height * canvas.width / canvas.height, height, 1);
    s.renderOrder = 2;
    return s;
  }

  /* A box L x W x H (along the planner's x, y, z) with its bottom centre
  ** at the origin: top in the colour, sides shaded, dark edges. */
  function box(size, colour) {
    var L = size[0], W = size[1], H = size[2];
    var geo = new THREE.BoxBufferGeometry(L, H, W);   /* three: x, y(up), z */
    geo.translate(0, H / 2, 0);
    /* BoxBufferGeometry's groups: +x, -x, +y (top), -y, +z, -z. */
    var k = [SIDE_SHADE[0], SIDE_SHADE[0], 1, SIDE_SHADE[2], SIDE_SHADE[1], SIDE_SHADE[1]];
    var mats = k.map(function (f) {
      return new THREE.MeshBasicMaterial({ color: rgb(colour, f) });
    });
    var mesh = new THREE.Mesh(geo, mats);
    var dark = colour[0] + colour[1] + colour[2] < 150;
    var edges = new THREE.LineSegments(new THREE.EdgesGeometry(geo),
      new THREE.LineBasicMaterial({ color: dark ? 0x9a9a9a : 0x202020 }));
    var g = new THREE.Group();
    g.add(mesh);
    g.add(edges);
    return g;
  }

  function dispose(obj) {
    obj.traverse(function (o) {
      if (o.geometry) o.geometry.dispose();
      if (o.material) {
        (Array.isArray(o.material) ? o.material : [o.material]).forEach(function (m) {
          if (m.map) m.map.dispose();
          m.dispose();
        });
      }
    });
  }

  /* The table: a top, a grid of inches (every 5 in darker), the x and y
  ** axes from the base, labelled. */
  function table(scene) {
    var g = new THREE.Group();
    var w = TABLE_X[1] - TABLE_X[0], d = TABLE_Y[1] - TABLE_Y[0];
    var top = new THREE.Mesh(new THREE.PlaneBufferGeometry(w, d),
      new THREE.MeshBasicMaterial({ color: rgb(TABLE) }));
    top.rotation.x = -Math.PI / 2;
    top.position.copy(toThree([(TABLE_X[0] + TABLE_X[1]) / 2, (TABLE_Y[0] + TABLE_Y[1]) / 2, -0.01]));
    g.add(top);
    var fine = [], bold = [], z = 0.002, i;
    for (i = TABLE_X[0]; i <= TABLE_X[1]; i++)
      (i % 5 === 0 ? bold : fine).push(toThree([i, TABLE_Y[0], z]), toThree([i, TABLE_Y[1], z]));
    for (i = TABLE_Y[0]; i <= TABLE_Y[1]; i++)
      (i % 5 === 0 ? bold : fine).push(toThree([TABLE_X[0], i, z]), toThree([TABLE_X[1], i, z]));
    [[fine, rgb(TABLE, 0.86)], [bold, rgb(TABLE, 0.66)]].forEach(function (pair) {
      var geo = new THREE.BufferGeometry().setFromPoints(pair[0]);
      g.add(new THREE.LineSegments(geo, new THREE.LineBasicMaterial({ color: pair[1] })));
    });
    var axes = new THREE.BufferGeometry().setFromPoints([
      toThree([0, 0, 0.004]), toThree([TABLE_X[1], 0, 0.004]),
      toThree([0, 0, 0.004]), toThree([0, TABLE_Y[1], 0.004])]);
    g.add(new THREE.LineSegments(axes, new THREE.LineBasicMaterial({ color: 0x3a3020 })));
    var lx = label('x', 0.9), ly = label('y', 0.9);
    lx.position.copy(toThree([TABLE_X[1] - 1, 0, 0]));
    ly.position.copy(toThree([0, TABLE_Y[1] - 1, 0]));
    g.add(lx);
    g.add(ly);
    scene.add(g);
  }

  /* The two stack spots of the planner: a square outline on the table and
  ** its name. */
  function stackSpot(name, p) {
    var g = new THREE.Group(), s = 0.9, z = 0.006;
    var pts = [[-s, -s], [s, -s], [s, s], [-s, s], [-s, -s]].map(function (q) {
      return toThree([p[0] + q[0], p[1] + q[1], p[2] + z]);
    });
    g.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(pts),
      new THREE.LineBasicMaterial({ color: 0x5a4a30 })));
    var l = label(name, 0.55, '#e8dcc0');
    l.position.copy(toThree([p[0] - s - 0.2, p[1], p[2]]));
    l.center.set(0.5, 1.0);
    g.add(l);
    return g;
  }

  /* A cylinder of radius r from a to b (three.js vectors); a zero length
  ** hides it. */
  function setRod(mesh, a, b) {
    var d = new THREE.Vector3().subVectors(b, a), len = d.length();
    mesh.visible = len > 1e-6;
    if (!mesh.visible) return;
    mesh.position.copy(a).addScaledVector(d, 0.5);
    mesh.scale.set(1, len, 1);
    mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), d.divideScalar(len));
  }

  function rod(r, mat) {
    return new THREE.Mesh(new THREE.CylinderBufferGeometry(r, r, 1, 20), mat);
  }

  function finite3(p) {
    return Array.isArray(p) && p.length === 3 && p.every(function (v) {
      return typeof v === 'number' && isFinite(v);
    });
  }

  function checkLinks(l) {
    var names = ['base', 'shoulder', 'elbow', 'wrist', 'tip'];
    for (var i = 0; i < names.length; i++)
      if (!finite3(l[names[i]])) throw new Error('RVGCell.setArm: links.' + names[i] + ' is not [x,y,z]');
    if (!Array.isArray(l.fingers) || l.fingers.length !== 2 || !finite3(l.fingers[0]) || !finite3(l.fingers[1]))
      throw new Error('RVGCell.setArm: links.fingers is not two [x,y,z]');
  }

  /* Links a fraction f of the way from a to b, point by point (for frames
  ** close together along a motion that CALC computed). */
  function mixLinks(a, b, f) {
    function m(p, q) { return [p[0] + f * (q[0] - p[0]), p[1] + f * (q[1] - p[1]), p[2] + f * (q[2] - p[2])]; }
    return {
      base: m(a.base, b.base), shoulder: m(a.shoulder, b.shoulder), elbow: m(a.elbow, b.elbow),
      wrist: m(a.wrist, b.wrist), tip: m(a.tip, b.tip),
      fingers: [m(a.fingers[0], b.fingers[0]), m(a.fingers[1], b.fingers[1])],
      grip: (a.grip || 0) + f * ((b.grip || 0) - (a.grip || 0))
    };
  }

  function create(element, options) {
    var THREE_ = global.THREE;
    if (!THREE_) throw new Error('RVGCell: three.js (global THREE) is not loaded');
    if (!webgl()) throw new Error('RVGCell: this browser has no WebGL');
    if (!element || !element.appendChild) throw new Error('RVGCell.create: element is not a DOM element');
    options = options || {};
    var stacks = options.stacks || STACKS;

    var renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(global.devicePixelRatio || 1);
    renderer.setClearColor(options.background !== undefined ? options.background : BACKGROUND);
    element.appendChild(renderer.domElement);
    renderer.domElement.style.display = 'block';

    var scene = new THREE.Scene();
    scene.add(new THREE.AmbientLight(0xffffff, 0.55));
    var sun = new THREE.DirectionalLight(0xffffff, 0.6);
    sun.position.copy(toThree([10, -8, 30]));
    scene.add(sun);
    table(scene);
    var stackGroup = new THREE.Group();
    scene.add(stackGroup);

    var persp = new THREE.PerspectiveCamera(40, 1, 0.5, 400);
    var ortho = new THREE.OrthographicCamera(-1, 1, 1, -1, 0.5, 400);
    var camera = persp, mode = 'orbit', controls = null;

    var partGroup = new THREE.Group();
    scene.add(partGroup);
    var parts = [], partMeshes = {};

    /* The arm: a base plate and column, upper arm, forearm, hand, the
    ** palm bar and two fingers, all re-posed by setArm. */
    var armMat = new THREE.MeshLambertMaterial({ color: 0xb8bcc4 });
    var darkMat = new THREE.MeshLambertMaterial({ color: 0x3c4048 });
    var arm = new THREE.Group();
    var plate = new THREE.Mesh(new THREE.BoxBufferGeometry(4.5, 0.6, 4.5), darkMat);
    var column = rod(1.25, armMat), upper = rod(0.6, armMat), fore = rod(0.5, armMat);
    var hand = rod(0.4, darkMat), palm = rod(0.25, darkMat);
    var finger = [rod(0.16, armMat), rod(0.16, armMat)];
    var joints = [0.75, 0.65, 0.5].map(function (r) {
      return new THREE.Mesh(new THREE.SphereBufferGeometry(r, 16, 12), darkMat);
    });
    [plate, column, upper, fore, hand, palm, finger[0], finger[1]].concat(joints).forEach(function (m) {
      arm.add(m);
    });
    arm.visible = false;
    scene.add(arm);
    var heldGroup = new THREE.Group();
    scene.add(heldGroup);
    var links = null, heldName = null;

    var unknown = global.document.createElement('div');
    unknown.textContent = 'arm position unknown';
    unknown.style.cssText = 'position:absolute;left:8px;top:8px;padding:2px 6px;' +
      'background:#a02020;color:#fff;font:13px sans-serif;display:none';
    if (global.getComputedStyle(element).position === 'static') element.style.position = 'relative';
    element.appendChild(unknown);

    function size() {
      var w = element.clientWidth || 640, h = element.clientHeight || 480;
      return { w: w, h: h };
    }

    function render() {
      renderer.render(scene, camera);
    }

    /* Fit the orthographic camera to half extents (in inches) across and
    ** up the screen, keeping the element's aspect. */
    function fitOrtho(halfW, halfH) {
      var s = size(), a = s.w / s.h;
      if (halfW / halfH < a) halfW = halfH * a; else halfH = halfW / a;
      ortho.left = -halfW; ortho.right = halfW; ortho.top = halfH; ortho.bottom = -halfH;
      ortho.zoom = 1;
      ortho.updateProjectionMatrix();
    }

    function newControls(rotate) {
      if (controls) controls.dispose();
      if (!THREE.OrbitControls) { controls = null; return; }
      controls = new THREE.OrbitControls(camera, renderer.domElement);
      controls.enableRotate = rotate;
      controls.screenSpacePanning = true;
      controls.addEventListener('change', render);
    }

    /* The four views.  top: looking down, x up the screen and y to the
    ** left; side: from the robot's right, x to the right and z up;
    ** front: facing the robot, its left on the right; orbit: a
    ** perspective three-quarter view that the mouse turns and zooms. */
    var VIEWS = {   /* up (three's axes), target, eye (planner frame), fit */
      top:   { up: [1, 0, 0], target: [7, 0, 0], eye: [7, 0, 100],  fit: [13, 11.5] },
      side:  { up: [0, 1, 0], target: [7, 0, 7], eye: [7, -100, 7], fit: [12.5, 9] },
      front: { up: [0, 1, 0], target: [7, 0, 7], eye: [100, 0, 7],  fit: [13, 9] },
      orbit: { up: [0, 1, 0], target: [6, 0, 4], eye: [27, -21, 19] }
    };
    function view(name) {
      var v = Object.prototype.hasOwnProperty.call(VIEWS, name) ? VIEWS[name] : null;
      if (!v) throw new Error('RVGCell.view: "' + name + '" is not top, side, front or orbit');
      var target = toThree(v.target);
      camera = v.fit ? ortho : persp;
      camera.up.set(v.up[0], v.up[1], v.up[2]);
      camera.position.copy(toThree(v.eye));
      if (v.fit) fitOrtho(v.fit[0], v.fit[1]);
      mode = name;
      camera.lookAt(target);
      newControls(name === 'orbit');
      if (controls) { controls.target.copy(target); controls.update(); }
      resize();
    }

    function resize() {
      var s = size();
      renderer.setSize(s.w, s.h);
      persp.aspect = s.w / s.h;
      persp.updateProjectionMatrix();
      if (camera === ortho) {
        /* keep the view's extents, new aspect */
        var hw = (ortho.right - ortho.left) / 2, hh = (ortho.top - ortho.bottom) / 2;
        var a = s.w / s.h;
        if (hw / hh > a) hh = hw / a; else hw = hh * a;
        ortho.left = -hw; ortho.right = hw; ortho.top = hh; ortho.bottom = -hh;
        ortho.updateProjectionMatrix();
      }
      render();
    }

    function partSize(p) {
      var s = p.size, roll = p.orientation && typeof p.orientation.roll === 'number' ? p.orientation.roll : 0;
      var turned = Math.abs(Math.round(roll / 90)) % 2 === 1;
      var rest = roll - 90 * Math.round(roll / 90);   /* a roll off the quarters */
      return { L: s[0], W: s[1], H: s[2], rest: rest, turned: turned };
    }

    function partColour(p) {
      var c = p.colour;
      if ((c === undefined || c === null) && p.attributes) c = p.attributes.colour;
      return colourOf(c);
    }

    /* One part's group: the box turned by its roll about z, its label at
    ** the top centre. */
    function partObject(p) {
      var s = partSize(p);
      var g = new THREE.Group();
      var b = box([s.L, s.W, s.H], partColour(p));
      b.rotation.y = (p.orientation && p.orientation.roll || 0) * Math.PI / 180;
      g.add(b);
      var l = label(String(p.name), 0.6);
      l.position.set(0, s.H + 0.05, 0);
      g.add(l);
      return g;
    }

    function checkPart(p, i) {
      var where = 'RVGCell.setParts: parts[' + i + ']';
      if (!p || typeof p.name !== 'string') throw new Error(where + ' has no name');
      if (!finite3(p.location)) throw new Error(where + ' (' + p.name + ') location is not [x,y,z]');
      if (!finite3(p.size) || p.size.some(function (v) { return v < 0; }))
        throw new Error(where + ' (' + p.name + ') size is not [L,W,H]');
    }

    function setParts(list) {
      if (!Array.isArray(list)) throw new Error('RVGCell.setParts: parts is not an array');
      list.forEach(checkPart);
      partGroup.children.slice().forEach(function (o) { partGroup.remove(o); dispose(o); });
      parts = list.slice();
      partMeshes = {};
      parts.forEach(function (p) {
        var g = partObject(p);
        g.position.copy(toThree(p.location));
        partMeshes[p.name] = g;
        partGroup.add(g);
      });
      placeHeld();
      render();
    }

    function setStacks(st) {
      stackGroup.children.slice().forEach(function (o) { stackGroup.remove(o); dispose(o); });
      Object.keys(st || {}).forEach(function (k) {
        if (finite3(st[k])) stackGroup.add(stackSpot(k, st[k]));
      });
      render();
    }

    /* A path through the cell (the fingertips' way through a program): a
    ** thin cyan line; null or [] removes it. */
    var pathLine = null;
    function setPath(points) {
      if (pathLine) { scene.remove(pathLine); dispose(pathLine); pathLine = null; }
      if (points === null || points === undefined || points.length === 0) { render(); return; }
      if (!Array.isArray(points) || !points.every(finite3))
        throw new Error('RVGCell.setPath: points is not an array of [x,y,z]');
      pathLine = new THREE.Line(new THREE.BufferGeometry().setFromPoints(points.map(toThree)),
        new THREE.LineBasicMaterial({ color: 0x4dd0e1 }));
      scene.add(pathLine);
      render();
    }

    function findPart(name) {
      for (var i = 0; i < parts.length; i++) if (parts[i].name === name) return parts[i];
      return null;
    }

    /* What the arm holds: the named part (or the part whose "on" is
    ** "gripper"), its bottom centre at the fingertips, its up along the
    ** hand away from the tip, its width across the jaws. */
    var heldObj = null, heldOf = null;   /* the held part's drawing, and its part */
    function dropHeld() {
      if (heldObj) { heldGroup.remove(heldObj); dispose(heldObj); }
      heldObj = null;
      heldOf = null;
    }
    function placeHeld() {
      parts.forEach(function (q) { partMeshes[q.name].visible = true; });
      var name = heldName;
      if (name === null || name === undefined) {
        for (var i = 0; i < parts.length; i++) if (parts[i].on === 'gripper') { name = parts[i].name; break; }
      }
      var p = typeof name === 'string' ? findPart(name) : (name && name.size ? name : null);
      if (!p || !links) { dropHeld(); return; }
      if (partMeshes[p.name]) partMeshes[p.name].visible = false;
      if (heldOf !== p) {                 /* built once per part, moved per frame */
        dropHeld();
        var s = partSize(p);
        heldObj = box([s.L, s.W, s.H], partColour(p));
        var l = label(String(p.name), 0.6);
        l.position.set(0, s.H + 0.05, 0);
        heldObj.add(l);
        heldOf = p;
        heldGroup.add(heldObj);
      }
      var tip = toThree(links.tip), wrist = toThree(links.wrist);
      var up = new THREE.Vector3().subVectors(wrist, tip).normalize();
      var across = new THREE.Vector3().subVectors(toThree(links.fingers[0]), toThree(links.fingers[1]));
      if (across.length() < 1e-6) {
        var a = Math.atan2(links.tip[1], links.tip[0]);
        across = toThree([-Math.sin(a), Math.cos(a), 0]);
      }
      across.addScaledVector(up, -across.dot(up)).normalize();
      /* The box's local axes in three: x = L, y = H (up), z = W, which is
      ** -across (three's z is the planner's -y); x = y cross z. */
      var fwd = new THREE.Vector3().crossVectors(across, up);
      var basis = new THREE.Matrix4().makeBasis(fwd, up, across.clone().negate());
      heldObj.quaternion.setFromRotationMatrix(basis);
      heldObj.position.copy(tip);
    }

    function setArm(l, held) {
      if (l === null || l === undefined) {
        links = null;
        arm.visible = false;
        unknown.style.display = 'block';
      } else {
        checkLinks(l);
        links = l;
        var base = toThree(l.base), sh = toThree(l.shoulder), el = toThree(l.elbow);
        var wr = toThree(l.wrist), tip = toThree(l.tip);
        var f0 = toThree(l.fingers[0]), f1 = toThree(l.fingers[1]);
        plate.position.copy(base).add(new THREE.Vector3(0, 0.3, 0));
        setRod(column, base, sh);
        setRod(upper, sh, el);
        setRod(fore, el, wr);
        /* the palm 55% of the way from the wrist to the tip; the fingers
        ** from the palm bar to the fingertips */
        var pc = wr.clone().lerp(tip, 0.55);
        var b0 = pc.clone().add(f0.clone().sub(tip)), b1 = pc.clone().add(f1.clone().sub(tip));
        setRod(hand, wr, pc);
        var half = b0.clone().sub(b1);
        if (half.length() < 0.5) {
          var dir = half.length() > 1e-6 ? half.normalize() : toThree([0, 1, 0]);
          b0 = pc.clone().addScaledVector(dir, 0.25);
          b1 = pc.clone().addScaledVector(dir, -0.25);
        }
        setRod(palm, b1.clone().addScaledVector(b0.clone().sub(b1).normalize(), -0.2),
               b0.clone().addScaledVector(b0.clone().sub(b1).normalize(), 0.2));
        setRod(finger[0], pc.clone().add(f0.clone().sub(tip)), f0);
        setRod(finger[1], pc.clone().add(f1.clone().sub(tip)), f1);
        joints[0].position.copy(sh);
        joints[1].position.copy(el);
        joints[2].position.copy(wr);
        arm.visible = true;
        unknown.style.display = 'none';
      }
      heldName = held === undefined ? null : held;
      placeHeld();
      render();
    }

    /* Play a motion's frames (links, both ends included) over ms
    ** milliseconds, mixing neighbouring frames; calls done() at the end.
    ** A new animate() or setArm() stops the one running. */
    var anim = 0;
    function animate(frames, ms, held, done) {
      if (!Array.isArray(frames) || frames.length === 0) throw new Error('RVGCell.animate: no frames');
      frames.forEach(checkLinks);
      var id = ++anim, t0 = null;
      ms = Math.max(0, ms || 0);
      function step(t) {
        if (id !== anim) return;
        if (t0 === null) t0 = t;
        var f = ms > 0 ? Math.min(1, (t - t0) / ms) : 1;
        var x = f * (frames.length - 1), i = Math.min(frames.length - 2, Math.floor(x));
        var l = frames.length === 1 ? frames[0] : mixLinks(frames[i], frames[i + 1], x - i);
        setArmQuiet(l, held);
        if (f < 1) global.requestAnimationFrame(step);
        else if (done) done();
      }
      global.requestAnimationFrame(step);
    }
    function setArmQuiet(l, held) {
      var keep = anim;
      setArm(l, held);
      anim = keep;
    }

    function project(p) {
      if (!finite3(p)) throw new Error('RVGCell.project: not [x,y,z]');
      var s = size();
      camera.updateMatrixWorld();
      var v = toThree(p).project(camera);
      return { x: (v.x + 1) / 2 * s.w, y: (1 - v.y) / 2 * s.h };
    }

    global.addEventListener('resize', resize);
    setStacks(stacks);
    view(options.view || 'orbit');

    return {
      setParts: setParts,
      setArm: function (l, held) { anim++; setArm(l, held); },
      setStacks: setStacks,
      setPath: setPath,
      animate: animate,
      view: view,
      viewName: function () { return mode; },
      arm: function () { return { links: links, held: heldName }; },
      project: project,
      render: render,
      resize: resize,
      canvas: renderer.domElement
    };
  }

  global.RVGCell = {
    create: create,
    webgl: webgl,
    colourOf: colourOf,
    colours: COLOURS,
    mixLinks: mixLinks
  };
})(this);
