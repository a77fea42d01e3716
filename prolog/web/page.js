/*
** page.js -- the live view's behaviour: the world, the events, the dialogue.
**
** The page reads /world.json, then follows the websocket /events
** (docs/web.md).  Events are played in order from one queue: a motion
** animates the arm through its frames (cell3d.js mixes neighbouring
** frames) for its duration_ms, and the events after it wait until it
** ends, so the parts, the task lines and the arm move in step; when the
** queue grows long the motions are played faster, to catch up.  The text
** box POSTs to /say; a question back is answered by the next line sent
** (with "answer": true).  Without WebGL the view is the SVG picture
** /cell.svg, fetched again on every world event.  The token travels as
** the cookie GET / set, so it is dropped from the address bar.
*/
(function () {
  'use strict';
  var view = document.getElementById('view');
  var statusEl = document.getElementById('status');
  var taskEl = document.getElementById('task');
  var subtaskEl = document.getElementById('subtask');
  var dialogue = document.getElementById('dialogue');
  var form = document.getElementById('say');
  var input = document.getElementById('text');

  var cell = null, img = null;
  var queue = [], busy = false, question = false, ws = null, lastWorld = null;

  if (window.history && window.history.replaceState) window.history.replaceState(null, '', '/');

  if (window.RVGCell && RVGCell.webgl()) {
    cell = RVGCell.create(view, {});
  } else {
    img = document.createElement('img');
    img.alt = 'the cell, top and side views';
    view.appendChild(img);
  }

  function line(text, cls) {
    var d = document.createElement('div');
    if (cls) d.className = cls;
    d.textContent = text;
    dialogue.appendChild(d);
    dialogue.scrollTop = dialogue.scrollHeight;
  }

  function showWorld(w) {
    lastWorld = w;
    if (cell) {
      cell.setStacks(w.stacks);
      cell.setParts(w.parts);
      cell.setArm(w.arm.known ? w.arm.links : null, w.arm.holding);
    } else {
      img.src = '/cell.svg?seq=' + w.seq;
    }
  }

  function loadWorld(then) {
    fetch('/world.json', { credentials: 'same-origin' })
      .then(function (r) { if (!r.ok) throw new Error('/world.json: ' + r.status); return r.json(); })
      .then(function (w) { showWorld(w); if (then) then(); })
      .catch(function (e) { statusEl.textContent = String(e.message || e); });
  }

  /* One event; next() when it is done (at once, or after its motion). */
  function play(e, next) {
    switch (e.type) {
    case 'hello': showWorld(e.world); return next();
    case 'world': showWorld(e.world); return next();
    case 'task_started': taskEl.textContent = e.goal; subtaskEl.textContent = '\u00a0'; return next();
    case 'task_done': taskEl.textContent = e.goal + ' \u2014 done'; subtaskEl.textContent = '\u00a0'; return next();
    case 'task_failed': taskEl.textContent = 'failed: ' + e.reason; return next();
    case 'say':
      if (/^SUB TASK:/.test(e.text)) subtaskEl.textContent = e.text.replace(/^SUB TASK:\s*/, '');
      return next();
    case 'answer':
      if (e.source !== 'web') line(e.text, 'shell');
      return next();
    case 'motion':
      if (!cell || !e.frames || e.frames.length === 0) return next();
      var ms = e.duration_ms || 0;
      if (queue.length > 40) ms = 0; else if (queue.length > 12) ms = ms / 4;
      cell.animate(e.frames, ms, e.held, next);
      return;
    case 'resync':
      queue = [];
      return loadWorld(next);
    default:
      return next();
    }
  }

  function pump() {
    if (busy || queue.length === 0) return;
    busy = true;
    var e = queue.shift();
    play(e, function () { busy = false; pump(); });
  }

  function connect() {
    var proto = location.protocol === 'https:' ? 'wss://' : 'ws://';
    ws = new WebSocket(proto + location.host + '/events');
    ws.onopen = function () { statusEl.textContent = 'live'; };
    ws.onmessage = function (m) {
      var e;
      try { e = JSON.parse(m.data); } catch (err) { return; }
      queue.push(e);
      pump();
    };
    ws.onclose = function () {
      statusEl.textContent = 'disconnected; retrying';
      ws = null;
      setTimeout(connect, 2000);
    };
  }

  form.addEventListener('submit', function (ev) {
    ev.preventDefault();
    var text = input.value.trim();
    if (!text) return;
    input.value = '';
    line((question ? 'answer> ' : '> ') + text, 'you');
    var body = { text: text };
    if (question) body.answer = true;
    fetch('/say', {
      method: 'POST', credentials: 'same-origin',
      headers: { 'Content-Type': 'application/json' },
      body: JSON.stringify(body)
    }).then(function (r) { return r.json(); }).then(function (r) {
      if (r.answer) line(r.answer.replace(/\n$/, ''));
      question = r.status === 'question';
      if (question) {
        line(r.question, 'question');
        input.placeholder = 'your answer to: ' + r.question;
      } else {
        input.placeholder = 'type English, e.g. put part1 on part3';
      }
      if (!ws && r.world) showWorld(r.world);
    }).catch(function (e) { line('error: ' + (e.message || e)); });
  });

  document.getElementById('views').addEventListener('click', function (ev) {
    var v = ev.target.getAttribute && ev.target.getAttribute('data-view');
    if (v && cell) cell.view(v);
  });

  loadWorld(connect);

  /* For tests and the curious: the renderer, and whether all is shown. */
  window.rvgPage = {
    cell: cell,
    idle: function () { return !busy && queue.length === 0 && lastWorld !== null; },
    world: function () { return lastWorld; }
  };
})();
