"""Optional numba kernel of the route solver (model/route.py): Dijkstra on the implicit grid.

No graph is built: the cost of a move a→b is evaluated on the fly, once per directed
edge, with exactly the formulas of :func:`model.route.evaluate_moves` (docs/model-route.md);
the priority queue is a radix heap over the keys' bit patterns (exact, monotone).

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

__all__ = ["AVAILABLE", "dijkstra_grid", "precompute_moves", "trace_grid", "jit_is_compiled"]


def _jit(func):
    """``numba.njit`` with on-disk caching where possible, without it otherwise."""
    try:
        return numba.njit(cache=True, nogil=True)(func)
    except Exception:  # noqa: BLE001 - no writable cache locator
        return numba.njit(cache=False, nogil=True)(func)


TILE_BITS = 4
"""Cells are stored in 16 × 16 tiles (row-major inside a tile, tiles row-major): the search
front then touches few cache lines and pages.  route.py converts to and from this order."""
TILE = 1 << TILE_BITS
_TMASK = TILE - 1


def _tid(r, c, ntc):
    """Tiled storage index of cell (r, c); ``ntc`` = number of tile columns."""
    return ((((r >> TILE_BITS) * ntc + (c >> TILE_BITS)) << (2 * TILE_BITS))
            | ((r & _TMASK) << TILE_BITS) | (c & _TMASK))


def _edge_cost(ra, ca, a, b, d, ntc, z, gx, gy, fbi, dis, has_dis, cross, geom, scal):
    """Cost of the move a→b in direction d (inf where no-go); mirrors route.evaluate_moves.

    ``z``, ``gx``, ``gy``, ``fbi``: elevation, gradient (dz/dx east, dz/dy north) and F_b with
    inf where the cell is no-go (columns of one packed (N, 4) array for locality, or
    contiguous arrays).  ``cross[d]`` = (has_cross, r1, c1, r2, c2): cells the move passes
    that must be open.  ``geom[d]`` = (h, mx, my, |m|·tan(lateral limit), h·tan(−5°),
    h·tan(−15°)).  ``scal`` = (W, P_net, F_min, 1/v_max, P_net/v_min, time_cost, −10°,
    linear slope of table 3.1, k_min, cos(10°), sin(10°), 1/P_net).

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
        if fbi[_tid(ra + cross[d, 1], ca + cross[d, 2], ntc)] == np.inf:
            return np.inf
        if fbi[_tid(ra + cross[d, 3], ca + cross[d, 4], ntc)] == np.inf:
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


def _precompute(nrows, ncols, ntc, reverse, w, z, gx, gy, fbi, dis, has_dis, offs, cross, geom, scal):
    """All move costs, in parallel: w[u, d] is the cost the search needs when it settles u.

    Forward: w[a, d] = cost(a → a + off[d]).  Reverse: w[b, d] = cost(b − off[d] → b).
    inf where the other cell is off the grid.  u is a tiled index (see :func:`_tid`).
    """
    ndir = offs.shape[0]
    ntiles = w.shape[0] >> (2 * TILE_BITS)
    for t in numba.prange(ntiles):
        r0 = (t // ntc) << TILE_BITS
        c0 = (t % ntc) << TILE_BITS
        for k in range(TILE * TILE):
            r = r0 + (k >> TILE_BITS)
            c = c0 + (k & _TMASK)
            u = (t << (2 * TILE_BITS)) | k
            for d in range(ndir):
                if reverse:
                    rv = r - offs[d, 0]
                    cv = c - offs[d, 1]
                else:
                    rv = r + offs[d, 0]
                    cv = c + offs[d, 1]
                if r >= nrows or c >= ncols or rv < 0 or rv >= nrows or cv < 0 or cv >= ncols:
                    w[u, d] = np.inf
                elif reverse:
                    w[u, d] = _edge_cost(rv, cv, _tid(rv, cv, ntc), u, d, ntc, z, gx, gy, fbi, dis,
                                         has_dis, cross, geom, scal)
                else:
                    w[u, d] = _edge_cost(r, c, u, _tid(rv, cv, ntc), d, ntc, z, gx, gy, fbi, dis,
                                         has_dis, cross, geom, scal)


def _dijkstra(nrows, ncols, ntc, sources, reverse, targets, limit, cost, back, pre, w,
              z, gx, gy, fbi, dis, has_dis, offs, cross, geom, scal):
    """Exact Dijkstra from ``sources`` (flat indices) on the directed grid.

    Forward: cost[b] = cheapest cost of reaching b from a source; back[b] = direction of
    the last move.  Reverse: cost[a] = cheapest cost from a to a source, moves a→b
    evaluated in travel direction; back[a] = direction of the first move.  Stops when all
    ``targets`` are settled or the smallest key exceeds ``limit``; all cell indices
    (sources, targets, cost, back, w, z, …) are tiled (:func:`_tid`); unsettled cells get
    cost inf and back −1.  Returns the number of settled cells.  ``pre``: take move costs
    from the table ``w`` (see :func:`_precompute`) instead of pricing them on the fly.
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
        tile = u >> (2 * TILE_BITS)
        ru = ((tile // ntc) << TILE_BITS) | ((u >> TILE_BITS) & _TMASK)
        cc = ((tile % ntc) << TILE_BITS) | (u & _TMASK)
        for d in range(ndir):
            if reverse:
                rv = ru - offs[d, 0]
                cv = cc - offs[d, 1]
            else:
                rv = ru + offs[d, 0]
                cv = cc + offs[d, 1]
            if rv < 0 or rv >= nrows or cv < 0 or cv >= ncols:
                continue
            v = _tid(rv, cv, ntc)
            if state[v] == 1:
                continue
            if pre:
                wd = w[u, d]
            elif reverse:
                wd = _edge_cost(rv, cv, v, u, d, ntc, z, gx, gy, fbi, dis, has_dis, cross, geom, scal)
            else:
                wd = _edge_cost(ru, cc, u, v, d, ntc, z, gx, gy, fbi, dis, has_dis, cross, geom, scal)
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
    _tid = _jit(_tid)
    _edge_cost = _jit(_edge_cost)
    _bitlen = _jit(_bitlen)
    _grow_pool = _jit(_grow_pool)
    _dijkstra = _jit(_dijkstra)
    try:
        _precompute = numba.njit(cache=True, nogil=True, parallel=True)(_precompute)
    except Exception:  # noqa: BLE001
        _precompute = numba.njit(cache=False, nogil=True, parallel=True)(_precompute)
    _trace = _jit(_trace)


def dijkstra_grid(*args):
    """Run the kernel (see :func:`_dijkstra` for the arguments)."""
    if not AVAILABLE:
        raise RuntimeError("numba is not available")
    return _dijkstra(*args)


def precompute_moves(*args):
    """Fill the (N, K) move-cost table in parallel (see :func:`_precompute`)."""
    if not AVAILABLE:
        raise RuntimeError("numba is not available")
    return _precompute(*args)


def trace_grid(start, reverse, back, offs, ncols, max_steps):
    """Backlink walk in compiled code (plain Python when numba is missing)."""
    return _trace(start, reverse, back, offs, ncols, max_steps)


def jit_is_compiled() -> bool:
    """True once the kernel has a compiled specialisation (loaded from cache or built)."""
    return AVAILABLE and bool(_dijkstra.signatures)
