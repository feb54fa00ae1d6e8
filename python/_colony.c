/* colony._colony: the Python module's C half, over the public API (include/colony.h) with the numpy C API.
 * The Python half (python/colony/__init__.py) gives it its names and documentation.
 *
 * Stepping releases the GIL; SIGINT while stepping (in the main thread) stops the simulation between steps and
 * raises KeyboardInterrupt, the simulation usable as it stands. Errors raise colony.Error (colony.SceneError for a
 * bad scene or override) carrying colony's message; the library's warnings become Python warnings
 * (colony.ColonyWarning), its other messages the simulation's log. */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#include <numpy/arrayobject.h>

#include "colony.h"
#include "colony_theory.h"
#include "api/api.h"
#include "app/app.h"
#include "render/render.h"

#include <math.h>
#include <pthread.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static PyObject *Error, *SceneError, *ColonyWarning;
static pthread_t main_thread;

static PyObject *raise_err(const col_err *e)
{
    PyObject *cls = e->status == 2 ? SceneError : Error;
    PyObject *exc = PyObject_CallFunction(cls, "s", e->msg);
    if (exc) {
        PyObject *where = PyUnicode_FromString(e->where);
        if (where) PyObject_SetAttrString(exc, "where", where);
        Py_XDECREF(where);
        PyErr_SetObject(cls, exc);
        Py_DECREF(exc);
    }
    return NULL;
}

/* ---------- messages collected while the GIL is released, handed to Python after ---------- */

typedef struct msgbuf {
    int n, cap;
    int *level;
    char **text;
    int progress;          /* print progress lines on stderr */
} msgbuf;

static void on_log(col_log_level level, const char *msg, void *user)
{
    msgbuf *b = user;
    if (b->n == b->cap) {
        const int cap = b->cap ? 2 * b->cap : 16;
        int *l = realloc(b->level, (size_t)cap * sizeof *l);
        if (l) b->level = l;
        char **t = realloc(b->text, (size_t)cap * sizeof *t);
        if (t) b->text = t;
        if (!l || !t) return;
        b->cap = cap;
    }
    char *copy = strdup(msg);
    if (!copy) return;
    b->level[b->n] = level, b->text[b->n] = copy, b->n++;
}

static void on_progress(const col_progress *p, void *user)
{
    const msgbuf *b = user;
    if (!b->progress || strcmp(p->task, "run")) return;
    if (p->final) fprintf(stderr, "\n");
    else fprintf(stderr, "\r  t = %.4g, %zu cells, %s = %.3f chi, ETA %.0f s   ", p->t, p->active, p->channel ? "L" : "R",
                 p->size_chi, p->eta);
}

/* the messages into warnings (warn) and log (a list, or NULL); 0, or -1 when a warning was turned into an error */
static int flush_messages(msgbuf *b, PyObject *log, int warn)
{
    int rc = 0;
    for (int k = 0; k < b->n; k++) {
        if (rc == 0 && warn && b->level[k] == COL_LOG_WARNING) {
            if (PyErr_WarnEx(ColonyWarning, b->text[k], 1) < 0) rc = -1;
        } else if (rc == 0 && log) {
            PyObject *m = PyUnicode_FromString(b->text[k]);
            if (!m || PyList_Append(log, m) < 0) rc = -1;
            Py_XDECREF(m);
        }
        free(b->text[k]);
    }
    b->n = 0;
    return rc;
}

/* ---------- SIGINT while stepping ---------- */

/* The stop flag of the simulation stepping in the main thread, which SIGINT sets (Python delivers SIGINT to the
 * main thread only); each simulation has its own flag, which interrupt() sets from any thread. */
static volatile int *main_stop;
static void on_sigint(int sig)
{
    if (main_stop) *main_stop = sig;
}

typedef struct sigguard {
    int active;
    struct sigaction old;
} sigguard;

/* while flag's simulation steps in the main thread, SIGINT stops it (unless the process ignores SIGINT) */
static void sigint_catch(sigguard *g, volatile int *flag)
{
    *flag = 0;
    g->active = pthread_equal(pthread_self(), main_thread) && sigaction(SIGINT, NULL, &g->old) == 0 &&
                g->old.sa_handler != SIG_IGN;
    if (!g->active) return;
    struct sigaction sa = {0};
    sa.sa_handler = on_sigint;
    sigemptyset(&sa.sa_mask);
    main_stop = flag;
    sigaction(SIGINT, &sa, NULL);
}

static void sigint_release(sigguard *g)
{
    if (!g->active) return;
    sigaction(SIGINT, &g->old, NULL);
    main_stop = NULL;
}

/* ---------- Simulation ---------- */

typedef struct {
    PyObject_HEAD
    colony_sim *sim;
    msgbuf msgs;
    PyObject *log;       /* list of str: set-up facts and the closing summary */
    int busy;            /* in a call that released the GIL (stepping, opening, closing, saving, drawing) */
    int closed;
    volatile int stop;   /* the run's interrupt flag: SIGINT (main thread) or -1 (interrupt()) */
} SimObject;

static int sim_ready(SimObject *self)
{
    if (!self->sim) {
        PyErr_SetString(Error, self->closed ? "the simulation is closed" : "the simulation is not open");
        return 0;
    }
    if (self->busy) {
        PyErr_SetString(Error, "the simulation is busy in another thread (stepping, saving or drawing); "
                               "sim.interrupt() stops a run");
        return 0;
    }
    return 1;
}

/* the overrides: a dict {"section.key": value} (True/False as true/false) or an iterable of "section.key=value" */
static int overrides(PyObject *set, char ***out, int *n)
{
    *out = NULL, *n = 0;
    if (!set || set == Py_None) return 0;
    PyObject *items = PyDict_Check(set)      ? PyDict_Items(set)
                      : PyUnicode_Check(set) ? Py_BuildValue("[O]", set) /* one "section.key=value" */
                                             : PySequence_List(set);
    if (!items) return -1;
    const Py_ssize_t m = PyList_GET_SIZE(items);
    char **v = calloc((size_t)m + 1, sizeof *v);
    if (!v) {
        Py_DECREF(items);
        PyErr_NoMemory();
        return -1;
    }
    int rc = 0;
    for (Py_ssize_t k = 0; k < m && rc == 0; k++) {
        PyObject *it = PyList_GET_ITEM(items, k), *s = NULL;
        if (PyTuple_Check(it) && PyTuple_GET_SIZE(it) != 2) {
            PyErr_SetString(PyExc_TypeError, "set: a (key, value) pair has two items");
        } else if (PyTuple_Check(it)) {
            PyObject *key = PyTuple_GET_ITEM(it, 0), *val = PyTuple_GET_ITEM(it, 1);
            PyObject *vs = PyBool_Check(val) ? PyUnicode_FromString(val == Py_True ? "true" : "false")
                                             : PyObject_Str(val);
            s = vs ? PyUnicode_FromFormat("%S=%U", key, vs) : NULL;
            Py_XDECREF(vs);
        } else if (PyUnicode_Check(it)) {
            s = it;
            Py_INCREF(s);
        } else {
            PyErr_SetString(PyExc_TypeError, "set: a dict {'section.key': value} or a list of 'section.key=value'");
        }
        const char *c = s ? PyUnicode_AsUTF8(s) : NULL;
        if (!c || !(v[k] = strdup(c))) rc = -1;
        Py_XDECREF(s);
    }
    Py_DECREF(items);
    if (rc) {
        for (Py_ssize_t k = 0; k < m; k++) free(v[k]);
        free(v);
        return -1;
    }
    *out = v, *n = (int)m;
    return 0;
}

static void free_overrides(char **v, int n)
{
    for (int k = 0; k < n; k++) free(v[k]);
    free(v);
}

static int Sim_init(SimObject *self, PyObject *args, PyObject *kw)
{
    static char *names[] = {"scene", "set", "threads", "output", "restart", "frame", "progress", NULL};
    PyObject *scene = Py_None, *set = NULL, *output = Py_None, *restart = Py_None;
    int threads = 0, progress = 0;
    long frame = COLONY_LATEST;
    if (!PyArg_ParseTupleAndKeywords(args, kw, "|OOiOOlp", names, &scene, &set, &threads, &output, &restart, &frame,
                                     &progress))
        return -1;
    if (self->sim || self->busy) {
        PyErr_SetString(Error, "the simulation is open already");
        return -1;
    }
    if (threads < 0 || threads > 4096) {
        PyErr_SetString(PyExc_ValueError, "threads: 0 (chosen by measured speed) or a count from 1 to 4096");
        return -1;
    }
    if ((scene == Py_None) == (restart == Py_None)) {
        PyErr_SetString(PyExc_TypeError, "give a scene (a path or INI text) or restart=RUN.h5, not both");
        return -1;
    }
    PyObject *sb = NULL, *ob = NULL, *rb = NULL;
    if ((scene != Py_None && !PyUnicode_FSConverter(scene, &sb)) ||
        (output != Py_None && !PyUnicode_FSConverter(output, &ob)) ||
        (restart != Py_None && !PyUnicode_FSConverter(restart, &rb))) {
        Py_XDECREF(sb), Py_XDECREF(ob);
        return -1;
    }
    char **sets;
    int nsets;
    if (overrides(set, &sets, &nsets)) {
        Py_XDECREF(sb), Py_XDECREF(ob), Py_XDECREF(rb);
        return -1;
    }
    if (!self->log && !(self->log = PyList_New(0))) {
        free_overrides(sets, nsets);
        Py_XDECREF(sb), Py_XDECREF(ob), Py_XDECREF(rb);
        return -1;
    }
    self->msgs.progress = progress;
    colony_options o = {.sets = (const char *const *)sets, .nsets = nsets,
                        .output = ob ? PyBytes_AS_STRING(ob) : NULL, .threads = threads,
                        .threads_from = threads > 0 ? "Simulation(threads=)" : NULL,
                        .report = {.log = on_log, .progress = on_progress, .user = &self->msgs},
                        .interrupt = &self->stop};
    col_err e = {0};
    int rc;
    sigguard g;
    colony_sim *sim = NULL;
    self->busy = 1;
    sigint_catch(&g, &self->stop); /* a passive medium's relaxation can take a while */
    Py_BEGIN_ALLOW_THREADS
    rc = rb ? colony_restart(&sim, PyBytes_AS_STRING(rb), frame, &o, &e)
            : colony_open(&sim, PyBytes_AS_STRING(sb), &o, &e);
    Py_END_ALLOW_THREADS
    sigint_release(&g);
    self->sim = sim, self->busy = 0;
    free_overrides(sets, nsets);
    Py_XDECREF(sb), Py_XDECREF(ob), Py_XDECREF(rb);
    if (flush_messages(&self->msgs, self->log, 1) < 0) rc = -2;
    if (rc == -2) return -1;
    if (rc) {
        if (self->stop == SIGINT) {
            PyErr_SetNone(PyExc_KeyboardInterrupt);
            return -1;
        }
        raise_err(&e);
        return -1;
    }
    return 0;
}

static void Sim_dealloc(SimObject *self)
{
    if (self->sim && !self->busy) {
        col_err e;
        colony_close(self->sim, &e);
        self->sim = NULL;
    }
    flush_messages(&self->msgs, NULL, 0);
    free(self->msgs.level), free(self->msgs.text);
    Py_XDECREF(self->log);
    Py_TYPE(self)->tp_free((PyObject *)self);
}

enum { RUN, ADVANCE, STEP };

static PyObject *stepping(SimObject *self, int what, double t, long n)
{
    if (!sim_ready(self)) return NULL;
    col_err e = {0};
    int rc;
    sigguard g;
    self->busy = 1;
    sigint_catch(&g, &self->stop);
    Py_BEGIN_ALLOW_THREADS
    rc = what == RUN ? colony_run(self->sim, &e) : what == ADVANCE ? colony_advance(self->sim, t, &e)
                                                                   : colony_step(self->sim, n, &e);
    Py_END_ALLOW_THREADS
    sigint_release(&g);
    self->busy = 0;
    if (flush_messages(&self->msgs, self->log, 1) < 0) return NULL;
    if (rc) return raise_err(&e);
    if (self->stop == SIGINT) { /* Ctrl-C: between steps, or after the last one (then the run is done anyway) */
        PyErr_SetNone(PyExc_KeyboardInterrupt);
        return NULL;
    }
    Py_INCREF(self);
    return (PyObject *)self;
}

static PyObject *Sim_run(SimObject *self, PyObject *unused)
{
    (void)unused;
    return stepping(self, RUN, 0, 0);
}

static PyObject *Sim_advance(SimObject *self, PyObject *args, PyObject *kw)
{
    static char *names[] = {"t", NULL};
    double t;
    if (!PyArg_ParseTupleAndKeywords(args, kw, "d", names, &t)) return NULL;
    return stepping(self, ADVANCE, t, 0);
}

static PyObject *Sim_step(SimObject *self, PyObject *args, PyObject *kw)
{
    static char *names[] = {"n", NULL};
    long n = 1;
    if (!PyArg_ParseTupleAndKeywords(args, kw, "|l", names, &n)) return NULL;
    if (n < 0) {
        PyErr_SetString(PyExc_ValueError, "step(n): n >= 0");
        return NULL;
    }
    return stepping(self, STEP, 0, n);
}

static PyObject *array_of(const colony_array *a)
{
    static const int types[] = {[COLONY_F64] = NPY_FLOAT64, [COLONY_I64] = NPY_INT64, [COLONY_I32] = NPY_INT32,
                                [COLONY_U8] = NPY_UINT8};
    npy_intp dims[2] = {(npy_intp)a->n, (npy_intp)a->width};
    PyObject *arr = PyArray_SimpleNew(a->width > 1 ? 2 : 1, dims, types[a->type]);
    if (!arr) return NULL;
    if (a->n) memcpy(PyArray_DATA((PyArrayObject *)arr), a->data, (size_t)PyArray_NBYTES((PyArrayObject *)arr));
    PyArray_CLEARFLAGS((PyArrayObject *)arr, NPY_ARRAY_WRITEABLE); /* a snapshot of the state, not a handle on it */
    return arr;
}

static PyObject *Sim_cells(SimObject *self, PyObject *args)
{
    const char *name;
    if (!PyArg_ParseTuple(args, "s", &name) || !sim_ready(self)) return NULL;
    colony_array a;
    col_err e = {0};
    if (colony_cells(self->sim, name, &a, &e)) {
        PyErr_SetString(PyExc_AttributeError, e.msg);
        return NULL;
    }
    return array_of(&a);
}

static PyObject *state_dict(const colony_state *st)
{
    return Py_BuildValue("{s:d,s:L,s:d,s:n,s:n,s:O,s:d,s:d,s:d,s:d,s:d,s:d,s:d,s:d,s:d}", "t", st->t, "steps",
                         (long long)st->steps, "dt", st->dt, "n", (Py_ssize_t)st->n, "active", (Py_ssize_t)st->active,
                         "channel", st->channel ? Py_True : Py_False, "size", st->size, "size_chi", st->size_chi,
                         "area", st->area, "theta1", st->theta1, "theta2", st->theta2, "chi", st->chi, "width",
                         st->width, "beta", st->beta, "wall_seconds", st->wall_seconds);
}

static PyObject *Sim_state(SimObject *self, PyObject *unused)
{
    (void)unused;
    if (!sim_ready(self)) return NULL;
    colony_state st;
    colony_observe(self->sim, &st);
    return state_dict(&st);
}

static PyObject *Sim_get(SimObject *self, PyObject *args)
{
    const char *name;
    if (!PyArg_ParseTuple(args, "s", &name) || !sim_ready(self)) return NULL;
    char v[512];
    col_err e = {0};
    if (colony_get(self->sim, name, v, sizeof v, &e)) {
        PyErr_SetString(PyExc_KeyError, e.msg);
        return NULL;
    }
    return PyUnicode_FromString(v);
}

static PyObject *Sim_path_call(SimObject *self, PyObject *args, int (*f)(colony_sim *, const char *, col_err *))
{
    PyObject *pb;
    if (!PyArg_ParseTuple(args, "O&", PyUnicode_FSConverter, &pb)) return NULL;
    if (!sim_ready(self)) {
        Py_DECREF(pb);
        return NULL;
    }
    col_err e = {0};
    int rc;
    self->busy = 1;
    Py_BEGIN_ALLOW_THREADS
    rc = f(self->sim, PyBytes_AS_STRING(pb), &e);
    Py_END_ALLOW_THREADS
    self->busy = 0;
    Py_DECREF(pb);
    if (rc) return raise_err(&e);
    Py_RETURN_NONE;
}

static PyObject *Sim_save(SimObject *self, PyObject *args) { return Sim_path_call(self, args, colony_save); }

static PyObject *Sim_write_frame(SimObject *self, PyObject *unused)
{
    (void)unused;
    if (!sim_ready(self)) return NULL;
    col_err e = {0};
    if (colony_write_frame(self->sim, &e)) return raise_err(&e);
    Py_RETURN_NONE;
}

static PyObject *Sim_write_restart(SimObject *self, PyObject *unused)
{
    (void)unused;
    if (!sim_ready(self)) return NULL;
    col_err e = {0};
    if (colony_write_restart(self->sim, &e)) return raise_err(&e);
    Py_RETURN_NONE;
}

static PyObject *Sim_close(SimObject *self, PyObject *unused)
{
    (void)unused;
    if (!self->sim && !self->busy) Py_RETURN_NONE; /* closing twice is harmless */
    if (!sim_ready(self)) return NULL;
    col_err e = {0};
    int rc;
    colony_sim *sim = self->sim;
    self->sim = NULL, self->closed = 1; /* before the GIL goes: no other thread reaches it any more */
    Py_BEGIN_ALLOW_THREADS
    rc = colony_close(sim, &e);
    Py_END_ALLOW_THREADS
    if (flush_messages(&self->msgs, self->log, 1) < 0) return NULL;
    if (rc) return raise_err(&e);
    Py_RETURN_NONE;
}

static PyObject *Sim_stopped(SimObject *self, void *unused)
{
    (void)unused;
    const char *s = self->sim ? colony_stopped(self->sim) : NULL;
    if (!s) Py_RETURN_NONE;
    return PyUnicode_FromString(s);
}

static PyObject *Sim_scene(SimObject *self, void *unused)
{
    (void)unused;
    if (!sim_ready(self)) return NULL;
    return PyUnicode_FromString(colony_scene_text(self->sim));
}

static PyObject *Sim_log(SimObject *self, void *unused)
{
    (void)unused;
    if (!self->log && !(self->log = PyList_New(0))) return NULL;
    Py_INCREF(self->log);
    return self->log;
}

static PyObject *Sim_interrupt(SimObject *self, PyObject *unused)
{
    (void)unused;
    self->stop = -1; /* read by the run between steps, in whichever thread it steps */
    Py_RETURN_NONE;
}

static PyObject *Sim_closed(SimObject *self, void *unused)
{
    (void)unused;
    return PyBool_FromLong(self->sim == NULL);
}

static PyMethodDef Sim_methods[] = {
    {"run", (PyCFunction)Sim_run, METH_NOARGS, "run() -> self: step to the scene's first stop condition"},
    {"advance", (PyCFunction)(void (*)(void))Sim_advance, METH_VARARGS | METH_KEYWORDS, "advance(t) -> self: step until time t"},
    {"step", (PyCFunction)(void (*)(void))Sim_step, METH_VARARGS | METH_KEYWORDS, "step(n=1) -> self: take n steps"},
    {"_cells", (PyCFunction)Sim_cells, METH_VARARGS, "_cells(name) -> numpy array (a copy)"},
    {"_state", (PyCFunction)Sim_state, METH_NOARGS, "_state() -> dict of observables"},
    {"get", (PyCFunction)Sim_get, METH_VARARGS, "get('section.key') -> str: the scene's setting"},
    {"save", (PyCFunction)Sim_save, METH_VARARGS, "save(path): a run file of the current state"},
    {"write_frame", (PyCFunction)Sim_write_frame, METH_NOARGS, "write_frame(): the state as a frame of the output"},
    {"write_restart", (PyCFunction)Sim_write_restart, METH_NOARGS, "write_restart(): the output's restart point"},
    {"close", (PyCFunction)Sim_close, METH_NOARGS, "close(): finish the output and free the simulation"},
    {"interrupt", (PyCFunction)Sim_interrupt, METH_NOARGS, "interrupt(): stop the current run/advance/step between steps"},
    {NULL, NULL, 0, NULL}};

static PyGetSetDef Sim_getset[] = {
    {"stopped", (getter)Sim_stopped, NULL, "the stop condition reached, 'interrupted', or None", NULL},
    {"scene", (getter)Sim_scene, NULL, "the scene as the run stores it", NULL},
    {"log", (getter)Sim_log, NULL, "the library's set-up facts and closing summary (warnings go to warnings)", NULL},
    {"closed", (getter)Sim_closed, NULL, "True once closed", NULL},
    {NULL, NULL, NULL, NULL, NULL}};

static PyTypeObject SimType = {
    PyVarObject_HEAD_INIT(NULL, 0).tp_name = "colony._colony.Simulation",
    .tp_basicsize = sizeof(SimObject),
    .tp_flags = Py_TPFLAGS_DEFAULT | Py_TPFLAGS_BASETYPE,
    .tp_new = PyType_GenericNew,
    .tp_init = (initproc)Sim_init,
    .tp_dealloc = (destructor)Sim_dealloc,
    .tp_methods = Sim_methods,
    .tp_getset = Sim_getset,
    .tp_doc = "The C simulation (colony.Simulation is the documented class).",
};

/* ---------- stored runs ---------- */

typedef struct {
    PyObject_HEAD
    colony_file *f;
} FileObject;

typedef struct {
    PyObject_HEAD
    colony_frame *fr;
} FrameObject;

static PyTypeObject FrameType;

static int File_init(FileObject *self, PyObject *args, PyObject *kw)
{
    static char *names[] = {"path", NULL};
    PyObject *pb;
    if (!PyArg_ParseTupleAndKeywords(args, kw, "O&", names, PyUnicode_FSConverter, &pb)) return -1;
    colony_file_close(self->f);
    self->f = NULL;
    col_err e = {0};
    int rc;
    Py_BEGIN_ALLOW_THREADS
    rc = colony_file_open(&self->f, PyBytes_AS_STRING(pb), &e);
    Py_END_ALLOW_THREADS
    Py_DECREF(pb);
    if (rc) {
        raise_err(&e);
        return -1;
    }
    return 0;
}

static void File_dealloc(FileObject *self)
{
    colony_file_close(self->f);
    Py_TYPE(self)->tp_free((PyObject *)self);
}

static int file_ready(FileObject *self)
{
    if (!self->f) PyErr_SetString(Error, "the run is closed");
    return self->f != NULL;
}

static PyObject *File_frame(FileObject *self, PyObject *args)
{
    long k;
    if (!PyArg_ParseTuple(args, "l", &k) || !file_ready(self)) return NULL;
    const long nf = (long)colony_file_frames(self->f);
    if (k < -nf || k >= nf) {
        PyErr_Format(PyExc_IndexError, "frame %ld: the run has %ld frames", k, nf);
        return NULL;
    }
    FrameObject *fo = PyObject_New(FrameObject, &FrameType);
    if (!fo) return NULL;
    col_err e = {0};
    int rc;
    Py_BEGIN_ALLOW_THREADS
    rc = colony_file_frame(self->f, k, &fo->fr, &e);
    Py_END_ALLOW_THREADS
    if (rc) {
        fo->fr = NULL;
        Py_DECREF(fo);
        return raise_err(&e);
    }
    return (PyObject *)fo;
}

static PyObject *File_close(FileObject *self, PyObject *unused)
{
    (void)unused;
    colony_file_close(self->f);
    self->f = NULL;
    Py_RETURN_NONE;
}

static PyObject *File_nframes(FileObject *self, void *u)
{
    (void)u;
    return file_ready(self) ? PyLong_FromSize_t(colony_file_frames(self->f)) : NULL;
}

static PyObject *File_status(FileObject *self, void *u)
{
    (void)u;
    return file_ready(self) ? PyUnicode_FromString(colony_file_status(self->f)) : NULL;
}

static PyObject *File_scene(FileObject *self, void *u)
{
    (void)u;
    return file_ready(self) ? PyUnicode_FromString(colony_file_scene(self->f)) : NULL;
}

static PyObject *File_overrides(FileObject *self, void *u)
{
    (void)u;
    return file_ready(self) ? PyUnicode_FromString(colony_file_overrides(self->f)) : NULL;
}

static PyMethodDef File_methods[] = {
    {"frame", (PyCFunction)File_frame, METH_VARARGS, "frame(k) -> the C frame k (k < 0 from the end)"},
    {"close", (PyCFunction)File_close, METH_NOARGS, "close the file"},
    {NULL, NULL, 0, NULL}};

static PyGetSetDef File_getset[] = {
    {"nframes", (getter)File_nframes, NULL, "complete frames", NULL},
    {"status", (getter)File_status, NULL, "/run/status", NULL},
    {"scene", (getter)File_scene, NULL, "the scene file's text the run carries", NULL},
    {"overrides", (getter)File_overrides, NULL, "its overrides, one 'section.key=value' a line", NULL},
    {NULL, NULL, NULL, NULL, NULL}};

static PyTypeObject FileType = {
    PyVarObject_HEAD_INIT(NULL, 0).tp_name = "colony._colony.File",
    .tp_basicsize = sizeof(FileObject),
    .tp_flags = Py_TPFLAGS_DEFAULT,
    .tp_new = PyType_GenericNew,
    .tp_init = (initproc)File_init,
    .tp_dealloc = (destructor)File_dealloc,
    .tp_methods = File_methods,
    .tp_getset = File_getset,
    .tp_doc = "A stored run (colony.open is the documented entry).",
};

static void Frame_dealloc(FrameObject *self)
{
    colony_frame_free(self->fr);
    PyObject_Free(self);
}

static PyObject *Frame_cells(FrameObject *self, PyObject *args)
{
    const char *name;
    if (!PyArg_ParseTuple(args, "s", &name)) return NULL;
    colony_array a;
    col_err e = {0};
    if (colony_frame_cells(self->fr, name, &a, &e)) {
        PyErr_SetString(PyExc_AttributeError, e.msg);
        return NULL;
    }
    return array_of(&a);
}

static PyObject *Frame_state(FrameObject *self, PyObject *unused)
{
    (void)unused;
    colony_state st;
    colony_frame_observe(self->fr, &st);
    PyObject *d = state_dict(&st);
    if (!d) return NULL;
    /* a frame stores no step count, dt or wall time */
    if (PyDict_DelItemString(d, "steps") < 0 || PyDict_DelItemString(d, "dt") < 0 ||
        PyDict_DelItemString(d, "wall_seconds") < 0) {
        Py_DECREF(d);
        return NULL;
    }
    const col_frame *cf = colony_frame_col(self->fr);
    PyObject *idx = PyLong_FromSize_t(cf->index);
    if (!idx || PyDict_SetItemString(d, "index", idx) < 0) {
        Py_XDECREF(idx);
        Py_DECREF(d);
        return NULL;
    }
    Py_DECREF(idx);
    return d;
}

static PyMethodDef Frame_methods[] = {
    {"_cells", (PyCFunction)Frame_cells, METH_VARARGS, "_cells(name) -> numpy array"},
    {"_state", (PyCFunction)Frame_state, METH_NOARGS, "_state() -> dict of observables"},
    {NULL, NULL, 0, NULL}};

static PyTypeObject FrameType = {
    PyVarObject_HEAD_INIT(NULL, 0).tp_name = "colony._colony.Frame",
    .tp_basicsize = sizeof(FrameObject),
    .tp_flags = Py_TPFLAGS_DEFAULT,
    .tp_dealloc = (destructor)Frame_dealloc,
    .tp_methods = Frame_methods,
    .tp_doc = "A stored frame (colony.Frame wraps it).",
};

/* ---------- the theory ---------- */

/* front(R0, t) -> R: Eq. (10) from R0 (chi) at the times t (t*, from 0), in chi */
static PyObject *th_curve(PyObject *args, int channel)
{
    double x0, beta = 0, lambda = 0;
    PyObject *tobj;
    if (!PyArg_ParseTuple(args, channel ? "dO|dd" : "dO", &x0, &tobj, &beta, &lambda)) return NULL;
    PyArrayObject *t = (PyArrayObject *)PyArray_FROMANY(tobj, NPY_FLOAT64, 1, 1, NPY_ARRAY_IN_ARRAY);
    if (!t) return NULL;
    const npy_intp n = PyArray_DIM(t, 0);
    PyObject *out = PyArray_SimpleNew(1, &n, NPY_FLOAT64);
    if (!out) {
        Py_DECREF(t);
        return NULL;
    }
    const double *tv = PyArray_DATA(t);
    double *ov = PyArray_DATA((PyArrayObject *)out);
    col_err e = {0};
    int rc = 0;
    if (!channel) rc = col_th_front(x0, tv, (size_t)n, ov, &e);
    else if (beta > 0 && lambda > 0) rc = col_th_channel_medium(x0, beta, lambda, tv, (size_t)n, ov, &e);
    else
        for (npy_intp k = 0; k < n; k++) ov[k] = col_th_channel_L(x0, tv[k]);
    Py_DECREF(t);
    if (rc) {
        Py_DECREF(out);
        return raise_err(&e);
    }
    return out;
}

static PyObject *th_front(PyObject *m, PyObject *args)
{
    (void)m;
    return th_curve(args, 0);
}

static PyObject *th_channel(PyObject *m, PyObject *args)
{
    (void)m;
    return th_curve(args, 1);
}

static PyObject *th_front_speed(PyObject *m, PyObject *args)
{
    (void)m;
    PyObject *robj;
    if (!PyArg_ParseTuple(args, "O", &robj)) return NULL;
    PyArrayObject *r = (PyArrayObject *)PyArray_FROMANY(robj, NPY_FLOAT64, 1, 1, NPY_ARRAY_IN_ARRAY);
    if (!r) return NULL;
    const npy_intp n = PyArray_DIM(r, 0);
    PyObject *u = PyArray_SimpleNew(1, &n, NPY_FLOAT64);
    if (u) {
        const double *rv = PyArray_DATA(r);
        double *uv = PyArray_DATA((PyArrayObject *)u);
        for (npy_intp k = 0; k < n; k++) uv[k] = col_th_front_speed(rv[k]);
    }
    Py_DECREF(r);
    return u;
}

/* profile(r, R, channel) -> (p/p_c, u/u0) at the positions r (chi) of a colony of size R (chi) */
static PyObject *th_profile(PyObject *m, PyObject *args)
{
    (void)m;
    double R;
    int channel;
    PyObject *robj;
    if (!PyArg_ParseTuple(args, "Odp", &robj, &R, &channel)) return NULL;
    PyArrayObject *r = (PyArrayObject *)PyArray_FROMANY(robj, NPY_FLOAT64, 1, 1, NPY_ARRAY_IN_ARRAY);
    if (!r) return NULL;
    const npy_intp n = PyArray_DIM(r, 0);
    PyObject *p = PyArray_SimpleNew(1, &n, NPY_FLOAT64), *u = PyArray_SimpleNew(1, &n, NPY_FLOAT64);
    if (!p || !u) {
        Py_DECREF(r), Py_XDECREF(p), Py_XDECREF(u);
        return NULL;
    }
    const double *rv = PyArray_DATA(r);
    double *pv = PyArray_DATA((PyArrayObject *)p), *uv = PyArray_DATA((PyArrayObject *)u);
    for (npy_intp k = 0; k < n; k++) {
        if (channel) col_th_profile_channel(rv[k], R, &pv[k], &uv[k]);
        else col_th_profile_free(rv[k], R, &pv[k], &uv[k]);
    }
    Py_DECREF(r);
    return Py_BuildValue("(NN)", p, u);
}

/* ---------- rendering, as colony render draws a frame ---------- */

static PyObject *render(PyObject *m, PyObject *args, PyObject *kw)
{
    (void)m;
    static char *names[] = {"frame", "color", "cmap", "range", "width", "height", "bare", "outline", "black", "png", NULL};
    PyObject *obj, *range = Py_None;
    const char *color = "size", *cmap = NULL;
    int w = 1024, h = 0, bare = 0, outline = 0, black = 0, png = 0;
    if (!PyArg_ParseTupleAndKeywords(args, kw, "O|szOiipppp", names, &obj, &color, &cmap, &range, &w, &h, &bare,
                                     &outline, &black, &png))
        return NULL;
    if (w < 16 || w > 16384 || h < 0 || h > 16384) {
        PyErr_SetString(PyExc_ValueError, "width in 16..16384, height 0 (from the colony's aspect) or up to 16384");
        return NULL;
    }
    colony_picture_opts pic = colony_picture_defaults("colony.render", COLONY_PIC_IMAGE);
    pic.field = color, pic.cmap = cmap, pic.w = w, pic.h = h, pic.bare = bare, pic.outline = outline, pic.black = black;
    if (range != Py_None) {
        PyObject *seq = PySequence_Fast(range, "range: (lo, hi)");
        if (!seq) return NULL;
        const int two = PySequence_Fast_GET_SIZE(seq) == 2;
        if (two) {
            pic.range[0] = PyFloat_AsDouble(PySequence_Fast_GET_ITEM(seq, 0));
            pic.range[1] = PyFloat_AsDouble(PySequence_Fast_GET_ITEM(seq, 1));
        }
        Py_DECREF(seq);
        if (PyErr_Occurred()) return NULL;
        if (!two || !isfinite(pic.range[0]) || !isfinite(pic.range[1]) || !(pic.range[0] < pic.range[1])) {
            PyErr_SetString(PyExc_ValueError, "range: (lo, hi), two finite numbers with lo < hi");
            return NULL;
        }
        pic.rangep = pic.range;
    }
    col_err e = {0};
    col_frame sim_frame;
    const col_frame *fr;
    SimObject *busy = NULL; /* the simulation drawn: its arrays are borrowed while the GIL is released */
    if (PyObject_TypeCheck(obj, &FrameType)) {
        fr = colony_frame_col(((FrameObject *)obj)->fr);
    } else if (PyObject_TypeCheck(obj, &SimType)) {
        SimObject *so = (SimObject *)obj;
        if (!sim_ready(so)) return NULL;
        if (colony_frame_of_sim(so->sim, &sim_frame, &e)) return raise_err(&e);
        fr = &sim_frame;
        busy = so, so->busy = 1;
    } else {
        PyErr_SetString(PyExc_TypeError, "render: a colony.Frame (run.frames[k]) or a colony.Simulation");
        return NULL;
    }
    colony_discset ds = {0};
    colr_ctx *c = NULL;
    colr_image im = {0};
    colr_view v;
    int sin_rc, rc;
    Py_BEGIN_ALLOW_THREADS
    rc = colony_picture_draw(fr, &pic, &c, &im, &ds, &v, &sin_rc, &e);
    Py_END_ALLOW_THREADS
    if (busy) busy->busy = 0;
    PyObject *out = NULL;
    if (rc) {
        raise_err(&e);
    } else if (png) { /* through a file: colr_png_write is the one PNG writer (its metadata as colony render's) */
        char path[] = "/tmp/colony_render_XXXXXX";
        const int fd = mkstemp(path);
        if (fd < 0) {
            PyErr_SetFromErrno(PyExc_OSError);
        } else {
            close(fd);
            char tbuf[64];
            snprintf(tbuf, sizeof tbuf, "%.17g", fr->t);
            const char *keys[] = {"Software", "colony:scene", "colony:time", "colony:color"};
            const char *vals[] = {"colony " COLONY_VERSION, fr->scene ? fr->scene : "", tbuf, pic.field};
            if (colr_png_write(path, &im, keys, vals, 4, &e)) {
                raise_err(&e);
            } else {
                FILE *f = fopen(path, "rb");
                const long len = f && fseek(f, 0, SEEK_END) == 0 ? ftell(f) : -1;
                if (len >= 0) {
                    rewind(f);
                    out = PyBytes_FromStringAndSize(NULL, len);
                    if (out && fread(PyBytes_AS_STRING(out), 1, (size_t)len, f) != (size_t)len) {
                        Py_CLEAR(out);
                        PyErr_SetString(PyExc_OSError, "cannot read the PNG back");
                    }
                } else {
                    PyErr_SetFromErrnoWithFilename(PyExc_OSError, path);
                }
                if (f) fclose(f);
            }
            remove(path);
        }
    } else {
        npy_intp dims[3] = {im.h, im.w, 3};
        out = PyArray_SimpleNew(3, dims, NPY_UINT8);
        if (out) memcpy(PyArray_DATA((PyArrayObject *)out), im.rgb, (size_t)im.w * (size_t)im.h * 3);
    }
    colony_discset_free(&ds);
    colr_image_free(&im);
    colr_ctx_free(c);
    return out;
}

static PyObject *field_names(PyObject *m, PyObject *unused)
{
    (void)m, (void)unused;
    PyObject *l = PyList_New(0);
    for (size_t k = 0; l && colony_field_name(k); k++) {
        PyObject *s = PyUnicode_FromString(colony_field_name(k));
        if (!s || PyList_Append(l, s) < 0) Py_CLEAR(l);
        Py_XDECREF(s);
    }
    return l;
}

static PyObject *status_outcome(PyObject *m, PyObject *args)
{
    (void)m;
    const char *s;
    if (!PyArg_ParseTuple(args, "s", &s)) return NULL;
    static const char *const names[] = {"done", "wall_time", "interrupted", "running", "failed"};
    return PyUnicode_FromString(names[colony_status_outcome(s)]);
}

static PyMethodDef module_methods[] = {
    {"front", th_front, METH_VARARGS, "front(R0, t) -> R (chi): Eq. (10)"},
    {"channel", th_channel, METH_VARARGS, "channel(L0, t[, beta, Lambda]) -> L (chi): Eq. (11), or with a slab"},
    {"front_speed", th_front_speed, METH_VARARGS, "front_speed(R) -> I1(R)/I0(R)"},
    {"profile", th_profile, METH_VARARGS, "profile(r, R, channel) -> (p/p_c, u/u0)"},
    {"render", (PyCFunction)(void (*)(void))render, METH_VARARGS | METH_KEYWORDS, "render(frame, ...) -> RGB array or PNG bytes"},
    {"field_names", field_names, METH_NOARGS, "the readable per-cell fields"},
    {"status_outcome", status_outcome, METH_VARARGS, "what a /run/status says"},
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef moduledef = {PyModuleDef_HEAD_INIT, "colony._colony", "colony's C half", -1, module_methods,
                                       NULL, NULL, NULL, NULL};

PyMODINIT_FUNC PyInit__colony(void)
{
    import_array();
    main_thread = pthread_self();
    col_err e = {0};
    if (col_init(&e)) {
        PyErr_SetString(PyExc_ImportError, e.msg);
        return NULL;
    }
    if (PyType_Ready(&SimType) < 0 || PyType_Ready(&FileType) < 0 || PyType_Ready(&FrameType) < 0) return NULL;
    PyObject *m = PyModule_Create(&moduledef);
    if (!m) return NULL;
    Error = PyErr_NewExceptionWithDoc("colony.Error", "colony's error: the message, and .where, the call chain",
                                      PyExc_RuntimeError, NULL);
    PyObject *bases = Error ? PyTuple_Pack(2, Error, PyExc_ValueError) : NULL;
    SceneError = bases ? PyErr_NewExceptionWithDoc("colony.SceneError", "a scene, override or input colony cannot run",
                                                   bases, NULL)
                       : NULL;
    Py_XDECREF(bases);
    ColonyWarning = PyErr_NewExceptionWithDoc("colony.ColonyWarning", "a warning of the library", PyExc_UserWarning, NULL);
    if (!Error || !SceneError || !ColonyWarning || PyModule_AddObject(m, "Error", Error) < 0 ||
        PyModule_AddObject(m, "SceneError", SceneError) < 0 || PyModule_AddObject(m, "ColonyWarning", ColonyWarning) < 0)
        return NULL;
    Py_INCREF(Error), Py_INCREF(SceneError), Py_INCREF(ColonyWarning); /* kept for raising */
    Py_INCREF(&SimType), Py_INCREF(&FileType), Py_INCREF(&FrameType);
    if (PyModule_AddObject(m, "Simulation", (PyObject *)&SimType) < 0 ||
        PyModule_AddObject(m, "File", (PyObject *)&FileType) < 0 ||
        PyModule_AddObject(m, "Frame", (PyObject *)&FrameType) < 0 ||
        PyModule_AddStringConstant(m, "version", COLONY_VERSION) < 0)
        return NULL;
    return m;
}
