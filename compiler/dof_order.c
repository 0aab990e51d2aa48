/*
 * dof_order.c — DOF numbering that keeps the matrices' band narrow.
 *
 * Nodes are ordered by reverse Cuthill–McKee (Cuthill & McKee 1969;
 * George 1971) on the graph whose edges are shaft elements and bearings,
 * starting each connected part from a node of least degree.  A single
 * shaft keeps its natural order; an inter-shaft bearing between distant
 * nodes of two rotors makes RCM interleave the two rotors' nodes.  Each
 * node's DOFs are then numbered consecutively in the local order
 * x, y, θx, θy, θz, z.
 */
#include "compiler/lower.h"

#include <stdlib.h>
#include <string.h>

typedef struct graph {
    int n;
    int *start; /* CSR adjacency */
    int *adj;
} graph;

static void add_edge(int *deg, int *pairs, int *np, int a, int b)
{
    if (a < 0 || b < 0 || a == b) return;
    pairs[2 * *np] = a;
    pairs[2 * *np + 1] = b;
    (*np)++;
    deg[a]++;
    deg[b]++;
}

/* The graph of the nodes; false (nothing to free) when out of memory. */
static bool node_graph(const ir_model *ir, graph *out)
{
    int maxe = ir->nelements + 2 * ir->nbearings;
    int *pairs = malloc((size_t)(2 * maxe + 2) * sizeof *pairs);
    int *deg = calloc((size_t)ir->nnodes + 1, sizeof *deg);
    graph g = {ir->nnodes, malloc((size_t)(ir->nnodes + 1) * sizeof(int)), NULL};
    if (!pairs || !deg || !g.start) {
        free(pairs), free(deg), free(g.start);
        return false;
    }
    int np = 0;
    for (int e = 0; e < ir->nelements; e++)
        add_edge(deg, pairs, &np, ir->elements[e].node1, ir->elements[e].node2);
    for (int b = 0; b < ir->nbearings; b++) {
        const ir_bearing *br = &ir->bearings[b];
        add_edge(deg, pairs, &np, br->node_a, br->node_b);
        add_edge(deg, pairs, &np, br->node_a, br->pedestal_node);
    }
    g.adj = malloc((size_t)(2 * np + 1) * sizeof(int));
    if (!g.adj) {
        free(pairs), free(deg), free(g.start);
        return false;
    }
    g.start[0] = 0;
    for (int i = 0; i < g.n; i++) g.start[i + 1] = g.start[i] + deg[i];
    memset(deg, 0, (size_t)g.n * sizeof *deg);
    for (int k = 0; k < np; k++) {
        int a = pairs[2 * k], b = pairs[2 * k + 1];
        g.adj[g.start[a] + deg[a]++] = b;
        g.adj[g.start[b] + deg[b]++] = a;
    }
    free(pairs);
    free(deg);
    *out = g;
    return true;
}

static int degree(const graph *g, int v)
{
    return g->start[v + 1] - g->start[v];
}

/* Cuthill–McKee order of all g->n nodes into `order`; false when out of memory. */
static bool cuthill_mckee(const graph *g, int *order)
{
    char *seen = calloc((size_t)g->n + 1, 1);
    if (!seen) return false;
    int head = 0, tail = 0;
    while (tail < g->n) {
        int startv = -1;
        for (int v = 0; v < g->n; v++)
            if (!seen[v] && (startv < 0 || degree(g, v) < degree(g, startv))) startv = v;
        seen[startv] = 1;
        order[tail++] = startv;
        while (head < tail) {
            int v = order[head++];
            int first = tail;
            for (int k = g->start[v]; k < g->start[v + 1]; k++) {
                int w = g->adj[k];
                if (seen[w]) continue;
                seen[w] = 1;
                order[tail++] = w;
            }
            /* neighbours by increasing degree, ties by node number (stable) */
            for (int i = first + 1; i < tail; i++) {
                int x = order[i], j = i - 1;
                while (j >= first && (degree(g, order[j]) > degree(g, x) ||
                                      (degree(g, order[j]) == degree(g, x) && order[j] > x))) {
                    order[j + 1] = order[j];
                    j--;
                }
                order[j + 1] = x;
            }
        }
    }
    free(seen);
    return true;
}

static int node_dof_count(const ir_model *ir, const ir_node *n, int *locals)
{
    if (n->kind == IR_NODE_PEDESTAL) {
        locals[0] = IR_UX;
        locals[1] = IR_UY;
        return 2;
    }
    int k = ir_dofs_per_node(ir->dofset);
    for (int i = 0; i < k; i++) locals[i] = i;
    return k;
}

static int half_bandwidth(const ir_model *ir, const graph *g)
{
    int hb = 0;
    for (int v = 0; v < g->n; v++) {
        int lo = ir->ndof, hi = -1;
        for (int k = 0; k < IR_NLOCAL; k++) {
            int d = ir->nodes[v].dof[k];
            if (d < 0) continue;
            if (d < lo) lo = d;
            if (d > hi) hi = d;
        }
        if (hi - lo > hb) hb = hi - lo;
        for (int k = g->start[v]; k < g->start[v + 1]; k++) {
            const ir_node *w = &ir->nodes[g->adj[k]];
            for (int j = 0; j < IR_NLOCAL; j++) {
                if (w->dof[j] < 0) continue;
                if (w->dof[j] - lo > hb) hb = w->dof[j] - lo;
                if (hi - w->dof[j] > hb) hb = hi - w->dof[j];
            }
        }
    }
    return hb;
}

bool lower_number_dofs(ir_model *ir)
{
    if (ir->nnodes == 0) return true;
    graph g;
    if (!node_graph(ir, &g)) return false;
    int *order = malloc((size_t)g.n * sizeof *order);
    if (!order || !cuthill_mckee(&g, order)) {
        free(order), free(g.start), free(g.adj);
        return false;
    }
    int next = 0;
    for (int i = g.n - 1; i >= 0; i--) { /* reversed */
        ir_node *n = &ir->nodes[order[i]];
        int locals[IR_NLOCAL];
        int k = node_dof_count(ir, n, locals);
        for (int j = 0; j < k; j++)
            if (!(n->fixed & 1u << locals[j])) n->dof[locals[j]] = next++;
    }
    ir->ndof = next;
    ir->half_bandwidth = half_bandwidth(ir, &g);
    free(order);
    free(g.start);
    free(g.adj);
    return true;
}
