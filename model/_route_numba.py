"""Optional numba kernels of the route solver (model/route.py): shortest paths on the implicit grid.

No graph is built.  Move costs follow exactly the formulas of
:func:`model.route.evaluate_moves` (docs/model.md): either all of them first, in
parallel, into a row-major table (:func:`_precompute_rowmajor`) searched with Dinitz's
bucket algorithm (:func:`_dinitz`), or on the fly once per directed edge in a radix-heap
Dijkstra (:func:`_dijkstra`; exact, monotone; also the fallback over the table).

Import guarded: when numba is missing :data:`AVAILABLE` is False and the package falls
back to the scipy engine.  ``cache=True`` keeps the compiled kernel next to this file
(or in numba's user cache); where no cache location is writable the kernel is compiled
without caching.
"""

from __future__ import annotations

import math

import numpy as np

try:  # pragma: no cover - depends on the environment
    import numba
except Exception:  # noqa: BLE001 - any import failure means "no numba"
    numba = None

AVAILABLE = numba is not None

__all__ = ["AVAILABLE", "dijkstra_grid", "dinitz_grid", "precompute_moves_rowmajor",
           "trace_grid", "jit_is_compiled"]


def _jit(func, **opts):
    """``numba.njit`` with on-disk caching where possible, without it otherwise."""
    try:
        return numba.njit(cache=True, nogil=True, **opts)(func)
    except Exception:  # noqa: BLE001 - no writable cache locator
        return numba.njit(cache=False, nogil=True, **opts)(func)


TILE_BITS = 4
"""Cells are stored in 16 × 16 tiles (row-major inside a tile, tiles row-major): the search
front then touches few cache lines and pages.  route.py converts to and from this order."""
TILE = 1 << TILE_BITS
_TMASK = TILE - 1


def _tid(r, c, ntc):
    """Tiled storage index of cell (r, c); ``ntc`` = number of tile columns."""
    return ((((r >> TILE_BITS) * ntc + (c >> TILE_BITS)) << (2 * TILE_BITS))
            | ((r & _TMASK) << TILE_BITS) | (c & _TMASK))


def _cell(r, c, ntc, ncols):
    """Storage index of cell (r, c): tiled (:func:`_tid`) when ``ntc`` > 0, row-major when 0."""
    if ntc > 0:
        return _tid(r, c, ntc)
    return r * ncols + c


def _edge_cost(ra, ca, a, b, d, ntc, ncols, z, gx, gy, fbi, dis, has_dis, cross, geom, scal):
    """Cost of the move a→b in direction d (inf where no-go); mirrors route.evaluate_moves.

    ``z``, ``gx``, ``gy``, ``fbi``: elevation, gradient (dz/dx east, dz/dy north) and F_b with
    inf where the cell is no-go (columns of one packed (N, 4) array for locality, or
    contiguous arrays).  ``cross[d]`` = (has_cross, r1, c1, r2, c2): cells the move passes
    that must be open.  ``geom[d]`` = (h, mx, my, |m|·tan(lateral limit), h·tan(−5°),
    h·tan(−15°)).  ``scal`` = (W, P_net, F_min, 1/v_max, P_net/v_min, time_cost, −10°,
    linear slope of table 3.1, k_min, cos(10°), sin(10°), 1/P_net).

    ``ntc`` = 0: cells are stored row-major with ``ncols`` columns.

    Division-free rewrite of the same formulas: with s·μ_G = Δz for α ≥ −5°,
    E = s·F = Δz·W + s·F̄_b (F̄_b = ½(F_b(a)+F_b(b))), floored at s·F_min; the power
    check P_net/F ≥ v_min is E ≤ s·P_net/v_min; time = s/min(v_max, P_net/F)
    = max(s/v_max, E/P_net).
    """
    fa = fbi[a]
    fbb = fbi[b]
    if fa == np.inf or fbb == np.inf:
        return np.inf
    if cross[d, 0] != 0:
        if fbi[_cell(ra + cross[d, 1], ca + cross[d, 2], ntc, ncols)] == np.inf:
            return np.inf
        if fbi[_cell(ra + cross[d, 3], ca + cross[d, 4], ntc, ncols)] == np.inf:
            return np.inf
    h = geom[d, 0]
    mx = geom[d, 1]
    my = geom[d, 2]
    # lateral inclination ≤ limit ⇔ |∇z·m⊥| ≤ |m|·tan(limit)   (seed-notes 9)
    if not abs(gx[a] * (-my) + gy[a] * mx) <= geom[d, 3]:
        return np.inf
    if not abs(gx[b] * (-my) + gy[b] * mx) <= geom[d, 3]:
        return np.inf
    dz = z[b] - z[a]
    s = math.sqrt(h * h + dz * dz)
    fmean = 0.5 * (fa + fbb)
    if dz >= geom[d, 4]:  # α ≥ −5°: μ_G = sin α = Δz/s
        e = dz * scal[0] + s * fmean
    elif dz > geom[d, 5]:  # −5° > α > −15°: linear piece of table 3.1
        e = s * (scal[7] * (math.degrees(math.atan2(dz, h)) - scal[6]) * scal[0] + fmean)
    else:  # α ≤ −15°: μ_G = sin(|α| − 10°) (seed-notes 6)
        e = (-dz * scal[9] - h * scal[10]) * scal[0] + s * fmean
    if e < s * scal[2]:
        e = s * scal[2]
    if not e <= s * scal[4]:  # eq 2.11
        return np.inf
    k = 1.0
    if has_dis:
        k = 0.5 * (dis[a] + dis[b])
        if k < scal[8]:
            k = scal[8]
    if scal[5] != 0.0:
        t = s * scal[3]
        tp = e * scal[11]
        if tp > t:
            t = tp
        return t * k
    return e * k


def _bitlen(x):
    """Number of significant bits of a uint64 (0 for 0)."""
    n = 0
    if x >= np.uint64(1) << np.uint64(32):
        x >>= np.uint64(32)
        n += 32
    if x >= np.uint64(1) << np.uint64(16):
        x >>= np.uint64(16)
        n += 16
    if x >= np.uint64(256):
        x >>= np.uint64(8)
        n += 8
    if x >= np.uint64(16):
        x >>= np.uint64(4)
        n += 4
    if x >= np.uint64(4):
        x >>= np.uint64(2)
        n += 2
    if x >= np.uint64(2):
        x >>= np.uint64(1)
        n += 1
    if x >= np.uint64(1):
        n += 1
    return n


def _grow_pool(pkey, pnode, pnext):
    m = pkey.shape[0]
    k2 = np.empty(2 * m, np.float64)
    n2 = np.empty(2 * m, np.int32)
    x2 = np.empty(2 * m, np.int32)
    k2[:m] = pkey
    n2[:m] = pnode
    x2[:m] = pnext
    return k2, n2, x2


def _dijkstra(nrows, ncols, ntc, sources, reverse, targets, limit, cost, back, pre, w,
              z, gx, gy, fbi, dis, has_dis, offs, cross, geom, scal):
    """Exact Dijkstra from ``sources`` (flat indices) on the directed grid.

    Forward: cost[b] = cheapest cost of reaching b from a source; back[b] = direction of
    the last move.  Reverse: cost[a] = cheapest cost from a to a source, moves a→b
    evaluated in travel direction; back[a] = direction of the first move.  Stops when all
    ``targets`` are settled or the smallest key exceeds ``limit``; all cell indices
    (sources, targets, cost, back, w, z, …) are tiled (:func:`_tid`), or row-major when
    ``ntc`` = 0; unsettled cells get
    cost inf and back −1.  Returns the number of settled cells.  ``pre``: take move costs
    from the table ``w`` (see :func:`_precompute_rowmajor`) instead of pricing them on the fly.
    """
    n = cost.shape[0]
    ndir = offs.shape[0]
    state = np.zeros(n, np.uint8)  # 1 settled, 2 target (not yet settled)
    remaining = 0
    for t in targets:
        if state[t] == 0:
            state[t] = 2
            remaining += 1
    # Radix heap (Ahuja et al. 1990) on the IEEE bit patterns of the keys: for keys >= 0
    # the uint64 patterns order like the floats, so it is exact.  Bucket i holds keys whose
    # highest bit differing from the last popped key is bit i−1 (bucket 0: equal keys).
    # Entries live in a pool of singly linked lists; stale entries are skipped when popped.
    fbits = np.zeros(1, np.float64)
    ubits = fbits.view(np.uint64)
    head = np.full(65, -1, np.int32)
    bsize = np.zeros(65, np.int64)
    cap = 1 << 16
    pkey = np.empty(cap, np.float64)
    pnode = np.empty(cap, np.int32)
    pnext = np.empty(cap, np.int32)
    used = 0
    free = -1
    last = np.uint64(0)
    total = 0
    for s in sources:
        if cost[s] != 0.0:
            cost[s] = 0.0
            back[s] = -1
            if used == pkey.shape[0]:
                pkey, pnode, pnext = _grow_pool(pkey, pnode, pnext)
            slot = used
            used += 1
            pkey[slot] = 0.0
            pnode[slot] = s
            pnext[slot] = head[0]
            head[0] = slot
            bsize[0] += 1
            total += 1
    settled = 0
    while total > 0:
        if head[0] < 0:
            i = 1
            while head[i] < 0:
                i += 1
            # new last = min of bucket i; move its entries to lower buckets
            j = head[i]
            m = pkey[j]
            while j >= 0:
                if pkey[j] < m:
                    m = pkey[j]
                j = pnext[j]
            fbits[0] = m
            last = ubits[0]
            j = head[i]
            head[i] = -1
            bsize[i] = 0
            while j >= 0:
                nxt = pnext[j]
                fbits[0] = pkey[j]
                b = _bitlen(ubits[0] ^ last)
                pnext[j] = head[b]
                head[b] = j
                bsize[b] += 1
                j = nxt
        slot = head[0]
        head[0] = pnext[slot]
        bsize[0] -= 1
        total -= 1
        cu = pkey[slot]
        u = pnode[slot]
        pnext[slot] = free
        free = slot
        if state[u] == 1 or cu > cost[u]:
            continue
        if cu > limit:
            break
        if state[u] == 2:
            remaining -= 1
        state[u] = 1
        settled += 1
        if remaining == 0 and targets.shape[0] > 0:
            break
        if ntc > 0:
            tile = u >> (2 * TILE_BITS)
            ru = ((tile // ntc) << TILE_BITS) | ((u >> TILE_BITS) & _TMASK)
            cc = ((tile % ntc) << TILE_BITS) | (u & _TMASK)
        else:
            ru = u // ncols
            cc = u - ru * ncols
        for d in range(ndir):
            if reverse:
                rv = ru - offs[d, 0]
                cv = cc - offs[d, 1]
            else:
                rv = ru + offs[d, 0]
                cv = cc + offs[d, 1]
            if rv < 0 or rv >= nrows or cv < 0 or cv >= ncols:
                continue
            v = _cell(rv, cv, ntc, ncols)
            if state[v] == 1:
                continue
            if pre:
                wd = w[u, d]
            elif reverse:
                wd = _edge_cost(rv, cv, v, u, d, ntc, ncols, z, gx, gy, fbi, dis, has_dis, cross, geom, scal)
            else:
                wd = _edge_cost(ru, cc, u, v, d, ntc, ncols, z, gx, gy, fbi, dis, has_dis, cross, geom, scal)
            nc = cu + wd
            if nc < cost[v]:
                cost[v] = nc
                back[v] = d
                if free >= 0:
                    slot = free
                    free = pnext[slot]
                else:
                    if used == pkey.shape[0]:
                        pkey, pnode, pnext = _grow_pool(pkey, pnode, pnext)
                    slot = used
                    used += 1
                fbits[0] = nc
                b = _bitlen(ubits[0] ^ last)
                pkey[slot] = nc
                pnode[slot] = v
                pnext[slot] = head[b]
                head[b] = slot
                bsize[b] += 1
                total += 1
    for i in range(n):
        if state[i] != 1:
            cost[i] = np.inf
            back[i] = -1
    return settled


def _precompute_rowmajor(nrows, ncols, reverse, w, wmin_row, wmax_row, z, gx, gy, fbi, dis, has_dis,
                         offs, cross, geom, scal):
    """All move costs of a row-major grid, in parallel over rows (the table of
    :func:`_dijkstra`: forward w[a, d] = cost(a → a + off[d]), reverse w[b, d] =
    cost(b − off[d] → b), inf off the grid).  Per row also the smallest positive and the
    largest finite entry (``wmin_row``, ``wmax_row``; inf / 0 when the row has none), for
    the bucket width of :func:`_dinitz`."""
    ndir = offs.shape[0]
    for rr in numba.prange(nrows):
        r = np.int64(rr)  # the prange index may be unsigned (unsigned | signed would be float)
        lo = np.inf
        hi = 0.0
        for c in range(ncols):
            u = r * ncols + c
            for d in range(ndir):
                if reverse:
                    rv = r - offs[d, 0]
                    cv = c - offs[d, 1]
                else:
                    rv = r + offs[d, 0]
                    cv = c + offs[d, 1]
                if rv < 0 or rv >= nrows or cv < 0 or cv >= ncols:
                    x = np.inf
                else:
                    v = rv * ncols + cv
                    if reverse:  # the move v → u
                        ra, ca, a, b = rv, cv, v, u
                    else:  # the move u → v
                        ra, ca, a, b = r, c, u, v
                    x = _edge_cost_inline(ra, ca, a, b, d, 0, ncols, z, gx, gy, fbi, dis, has_dis, cross, geom, scal)
                w[u, d] = x
                if x < np.inf:
                    if x > hi:
                        hi = x
                    if 0.0 < x < lo:
                        lo = x
        wmin_row[rr] = lo
        wmax_row[rr] = hi


def _dinitz(nrows, ncols, sources, reverse, targets, limit, cost, back, w, offs, inv_delta, nbuckets, nxt, prv):
    """Exact single/multi-source shortest paths with Dinitz's bucket algorithm (row-major cells).

    Bucket width Δ = 1 / ``inv_delta`` must be below the smallest positive move cost of the
    table ``w`` (:func:`_precompute_rowmajor`) by a relative margin larger than the
    rounding of the costs (route.py uses 1e-6).  A cell whose tentative cost lies in the
    current bucket [kΔ, (k+1)Δ) is then final: a route through any other unsettled cell
    costs at least kΔ + w_min > (k+1)Δ.  So the cells of a bucket are settled in any
    order (LIFO), a relaxation lands in a later bucket, and a settled cell is never
    improved again (so no "settled" flag is needed: relaxing it fails ``nc < cost[v]``).
    ``nbuckets`` ≥ ceil(w_max·inv_delta) + 2 buckets (a power of two) form a circular array of intrusive
    doubly linked lists over the cells (``nxt``, ``prv``: int32 arrays of N cells, ``prv``
    filled with −2 = "in no list"): O(1) insert, decrease-key and pop.

    Arguments and results as :func:`_dijkstra` (forward / reverse, ``targets``,
    ``limit``); returns the number of settled cells.
    """
    n = nrows * ncols
    ndir = offs.shape[0]
    foff = np.empty(ndir, np.int64)  # flat offset of the neighbour in direction d
    for d in range(ndir):
        if reverse:
            foff[d] = -(offs[d, 0] * ncols + offs[d, 1])
        else:
            foff[d] = offs[d, 0] * ncols + offs[d, 1]
    ntarget = targets.shape[0]
    is_target = np.zeros(n if ntarget > 0 else 1, np.uint8)
    remaining = 0
    for t in targets:
        if is_target[t] == 0:
            is_target[t] = 1
            remaining += 1
    head = np.full(nbuckets, -1, np.int32)
    mask = np.int64(nbuckets - 1)
    queued = 0
    for s in sources:
        if prv[s] == -2 and cost[s] != 0.0:
            cost[s] = 0.0
            back[s] = -1
            q = head[0]
            nxt[s] = q
            prv[s] = -1
            if q >= 0:
                prv[q] = s
            head[0] = s
            queued += 1
    cur = 0
    top = limit * inv_delta + 2.0  # no later bucket holds a cost ≤ limit
    settled = 0
    while queued > 0:
        hb = cur & mask
        u = head[hb]
        if u < 0:
            cur += 1
            if cur > top:
                break
            continue
        q = nxt[u]
        head[hb] = q
        if q >= 0:
            prv[q] = -1
        prv[u] = -2
        queued -= 1
        cu = cost[u]
        if cu > limit:  # final and above the limit: dropped (set to inf below)
            continue
        settled += 1
        if ntarget > 0 and is_target[u] != 0:
            remaining -= 1
            if remaining == 0:
                break
        ru = u // ncols
        cc = u - ru * ncols
        interior = 2 <= ru < nrows - 2 and 2 <= cc < ncols - 2
        for d in range(ndir):
            wd = w[u, d]
            if wd == np.inf:
                continue
            if interior:
                v = u + foff[d]
            else:
                if reverse:
                    rv = ru - offs[d, 0]
                    cv = cc - offs[d, 1]
                else:
                    rv = ru + offs[d, 0]
                    cv = cc + offs[d, 1]
                if rv < 0 or rv >= nrows or cv < 0 or cv >= ncols:
                    continue
                v = rv * ncols + cv
            nc = cu + wd
            if nc < cost[v]:
                p = prv[v]
                if p != -2:  # queued: unlink v from its bucket
                    kb = np.int64(cost[v] * inv_delta)
                    if kb < cur:
                        kb = cur
                    q = nxt[v]
                    if p >= 0:
                        nxt[p] = q
                    else:
                        head[kb & mask] = q
                    if q >= 0:
                        prv[q] = p
                else:
                    queued += 1
                cost[v] = nc
                back[v] = d
                kb = np.int64(nc * inv_delta)
                if kb < cur:
                    kb = cur
                hb2 = kb & mask
                q = head[hb2]
                nxt[v] = q
                prv[v] = -1
                if q >= 0:
                    prv[q] = v
                head[hb2] = v
    # cells still queued (stopped at the targets or the limit) and dropped ones are not exact
    for i in range(n):
        if prv[i] != -2 or cost[i] > limit:
            cost[i] = np.inf
            back[i] = -1
    return settled


def _trace(start, reverse, back, offs, ncols, max_steps):
    """Follow backlinks from ``start`` to a source; flat indices in walking order."""
    out = np.empty(max_steps + 1, np.int64)
    out[0] = start
    k = 1
    cell = start
    while back[cell] >= 0 and k <= max_steps:
        d = back[cell]
        r = cell // ncols
        c = cell - r * ncols
        if reverse:
            cell = (r + offs[d, 0]) * ncols + c + offs[d, 1]
        else:
            cell = (r - offs[d, 0]) * ncols + c - offs[d, 1]
        out[k] = cell
        k += 1
    return out[:k]


if AVAILABLE:
    # inlined into the kernels at numba-IR level: a call per move would pass (and count
    # references of) a dozen arrays
    _tid = _jit(_tid)
    _cell = _jit(_cell)
    # the table fill calls an IR-inlined copy (≈2× faster: no per-call passing and reference
    # counting of a dozen arrays); inlining everywhere would cost ~20 s of compile time
    _edge_cost_inline = _jit(_edge_cost, inline="always")
    _edge_cost = _jit(_edge_cost)
    _bitlen = _jit(_bitlen)
    _grow_pool = _jit(_grow_pool)
    _dijkstra = _jit(_dijkstra)
    _trace = _jit(_trace)
    _dinitz = _jit(_dinitz)
    try:
        _precompute_rowmajor = numba.njit(cache=True, nogil=True, parallel=True)(_precompute_rowmajor)
    except Exception:  # noqa: BLE001
        _precompute_rowmajor = numba.njit(cache=False, nogil=True, parallel=True)(_precompute_rowmajor)


def dijkstra_grid(*args):
    """Run the kernel (see :func:`_dijkstra` for the arguments)."""
    if not AVAILABLE:
        raise RuntimeError("numba is not available")
    return _dijkstra(*args)


def dinitz_grid(*args):
    """Run the bucket kernel (see :func:`_dinitz` for the arguments)."""
    if not AVAILABLE:
        raise RuntimeError("numba is not available")
    return _dinitz(*args)


def precompute_moves_rowmajor(*args):
    """Fill the row-major (N, K) move-cost table in parallel (see :func:`_precompute_rowmajor`)."""
    if not AVAILABLE:
        raise RuntimeError("numba is not available")
    return _precompute_rowmajor(*args)


def trace_grid(start, reverse, back, offs, ncols, max_steps):
    """Backlink walk in compiled code (plain Python when numba is missing)."""
    return _trace(start, reverse, back, offs, ncols, max_steps)


def jit_is_compiled() -> bool:
    """True once the kernel has a compiled specialisation (loaded from cache or built)."""
    return AVAILABLE and bool(_dinitz.signatures or _dijkstra.signatures)
