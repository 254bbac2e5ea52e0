/* stretch_internal.h — private: the time-domain stretch's state, shared by
 * stretch.c (configuration, create, queries), stretch_mesh.c (attachments
 * of the layout and of the buffers, nodes), stretch_model.c (rail
 * elements, supports and laws into M, C, K and Maxwell branches),
 * stretch_step.c (the Newmark step and the contact) and stretch_sparse.c
 * (compressed columns and KLU). */
#ifndef WR_STRETCH_INTERNAL_H
#define WR_STRETCH_INTERNAL_H

#include "stretch/stretch_rows.h"
#include "stretch/stretch_sparse.h"
#include "wr_stretch.h"

#define ST_GROUND (-1)
#define ST_MAX_RAILS 3 /* the stretch's rail and the two end tracks' */
#define ST_RB_BLOCK 8  /* dofs per block of the rail branches' states */
#define ST_COL_BLOCK 64 /* dofs per block of the wheels' columns' zero map */

/* A point attachment placed on the modelled rail. */
typedef struct st_att {
    wr_attachment a;
    int layout;     /* index among the layout's (reported) attachments, or -1 */
    char where[64]; /* names it in messages */
} st_att;

/* A scalar spring between dofs a (upper) and b (lower; ST_GROUND): the
 * static stiffness k, a dashpot c and Maxwell branches b0 .. b0+nb-1. */
typedef struct st_spring {
    int a, b;
    double k, c;
    int b0, nb;
    int gap;        /* 1 + its unilateral ballast (stretch_gap.c), or 0 */
} st_spring;

/* A Maxwell branch (spring k_j in series with a dashpot k_j tau_j) with
 * its force updated exactly for a displacement linear over the step:
 * f_{n+1} = e f_n + g (u_{n+1} - u_n), e = exp(-dt/tau),
 * g = k_j (tau/dt)(1 - e).  Rail branches scale a rail group's static
 * stiffness matrix by ratio = k_j / E. */
typedef struct st_branch {
    double k, e, g;
    double gam, hist; /* rail branches: (tau/dt)(1 - e) and ratio (1 - e) */
    int group;      /* rail branches: the rail group */
} st_branch;

/* The dofs and springs of a reported attachment. */
typedef struct st_support {
    double x;
    int rail, mass[2], spring[2]; /* -1: none */
} st_support;

typedef struct st_wheel {
    wr_stretch_wheel p;
    double z, v, a, Q, delta, w;
    size_t el;        /* first node of the cached columns */
    int have;         /* 1 once cols hold them */
    double *cols;     /* [4][n] columns of Keff^-1 at w of nodes el .. el+3 */
    double N[4];      /* weights of the force on w of nodes n0 .. n0+3 now */
    size_t n0;        /* first node carrying the force now */
    double C6[36];    /* static compliance block at the six dofs near it */
    double C6p[36];   /* the same of the bare rail around it (stretch_nearfield.c) */
    int have6p;       /* 1 if C6p holds it */
    size_t c6_el;     /* the element C6 belongs to */
    int have6;
    double dc;        /* exact static compliance minus the spread force's:
                         the part that stays quasi-static at kilohertz
                         (the bare rail's, stretch_nearfield.c) */
    double dr;        /* the rest, which acts through ql */
    double ql;        /* the contact force low-passed (N) */
    /* the kink over a support (stretch_kink.c) */
    int kspr;         /* the support's spring straddled now, or -1 */
    int kk;           /* its rail node is n0 + kk */
    double kc;        /* c(x): the kink's read-back per support force (m/N) */
    int kcol_spr;     /* the spring kcb belongs to */
    double *kcb;      /* [2][n]: Keff^-1 and K^-1 at that spring's lower dof */
    double *kcbs;     /* the second of them */
    size_t kcb_lo, kcb_hi; /* kcb's nonzeros */
} st_wheel;

struct wr_stretch {
    char errmsg[WR_ERRMSG_SIZE];
    wr_stretch_config cfg;  /* copy; cfg.layout.attachments not kept */
    wr_rail rails[ST_MAX_RAILS];
    int n_rails;
    double x_lo, x_hi;      /* the modelled rail, buffers included */
    double h, wavelength, period_error;
    /* attachments of layout and buffers */
    size_t n_att;
    st_att *att;
    /* mesh */
    size_t n_nodes;
    double *xn;
    int *el_rail;           /* element -> rail group */
    double *el_phi;         /* element -> 12 EI / (kappa G S L^2) */
    int *att_node;
    /* model */
    int n;                  /* dofs: 2 per node, then the masses */
    wr__csc M, K, Keff;
    wr__csc Kg[ST_MAX_RAILS]; /* static rail stiffness per rail group */
    int rail_has_branches[ST_MAX_RAILS];
    int rail_used[ST_MAX_RAILS]; /* 1 if an element lies in the region */
    size_t n_spr;
    st_spring *spr;
    size_t n_br;            /* scalar branches */
    st_branch *br;
    double *bf;             /* [n_br] their forces */
    double *br_e, *br_g;    /* [n_br] their e and g, contiguous (the step's loops) */
    double *sf;             /* [n_spr] the next predictor's force of each spring:
                               2 c (v_a - v_b) + sum_j (1 - e_j) f_j */
    unsigned char *col_nz;  /* [nw][n_col_blocks]: 1 where a block of
                               ST_COL_BLOCK dofs of a wheel's four columns
                               holds a nonzero (far from the wheel they
                               underflow to zero) */
    size_t n_col_blocks;
    int n_rb;               /* rail branches */
    st_branch *rb;
    double *rf;             /* their displacement-like states q_j (branch force
                               = (k_j / E) K_rail q_j), group by group, only
                               on the group's rail dofs, in blocks of
                               ST_RB_BLOCK dofs holding every branch (one
                               stream through memory per step): dof
                               d = rg_lo[g] + ST_RB_BLOCK b + k at
                               rf[rf_off[g] + ST_RB_BLOCK (b nb + j) + k]; a
                               last partial block is padded with zeros */
    int rg_lo[ST_MAX_RAILS], rg_hi[ST_MAX_RAILS]; /* rail dofs of a group: [lo, hi) */
    int rb_first[ST_MAX_RAILS], rb_n[ST_MAX_RAILS]; /* its branches in rb */
    size_t rf_off[ST_MAX_RAILS];
    double *rsum;           /* [ST_MAX_RAILS + 1][n]: sum_j (k_j/E)(1 - e_j) q_j
                               per rail group, the next step's history term,
                               then the vector M multiplies in the predictor */
    wr__rows MK;            /* rows of Kg[0..2] and M side by side: the
                               predictor's M y + sum_g Kg[g] rsum_g in one pass */
    size_t n_damp;          /* buffer dashpots to ground */
    int *damp_dof;
    double *damp_c;
    wr__klu *klu;
    wr__klu *kst;           /* the static stiffness matrix (wheels only) */
    double *scr6;           /* [6][n] static solves */
    /* reported supports */
    size_t n_sup;
    st_support *sup;
    double *env_max, *env_min; /* [WR_STRETCH_N_QUANTITIES][n_sup] */
    int env_init;
    int n_fixed, fixed[4];  /* dofs of pinned / clamped ends */
    /* state */
    double *u, *v, *a, *p0, *p1; /* displacements, velocities, accelerations, loads now and next */
    double *du, *rhs, *y;    /* scratch */
    double t;
    size_t steps, lost, solves;
    double work;
    int nw;
    st_wheel w[WR_STRETCH_MAX_WHEELS];
    int n_gap;              /* unilateral ballasts (stretch_gap.c) */
    struct st_gap *gap;
    double *gap_cols;       /* [n_gap][n] columns of Keff^-1 at their sleepers */
    double *gap_static;     /* [n_gap][n] columns of K^-1 there (wheels only) */
    double *gap_work;       /* [n_gap^2 + 3 n_gap] scratch */
    int *gap_piv;           /* [2 n_gap] scratch */
    double vz[WR_STRETCH_MAX_WHEELS]; /* the vehicle's staged wheels */
    int ql_on;              /* the correction split (stretch_nearfield.c) */
    double ql_a, ql_b;      /* the wheels' ql: ql' = a ql + b (Q + Q') */
    int kink_on;            /* the kink correction (stretch_kink.c) acts */
    int *node_spr;          /* [n_nodes] the first spring on the node's w, or -1 */
    double *kx;             /* the springs' shadows: [n_spr] chi, rate, force, next
                               H, then [n_br] their branches' (stretch_kink.c) */
    unsigned char *touched; /* [n_spr] 1 once a wheel has straddled the spring */
    int *tl;                /* those springs, in the order they were touched */
    size_t n_tl;
};

/* stretch_mesh.c: the attachments of the layout (as wr_finite places them)
 * and of the buffers, the rails, the nodes and elements. */
int wr__stretch_place(wr_stretch *s, const wr_finite_config *lay, wr_error *err);
int wr__stretch_mesh(wr_stretch *s, wr_error *err);
/* Element holding x (x in [x_lo, x_hi]) and the four shape functions of w
 * there (dofs 2e .. 2e+3). */
size_t wr__stretch_shape(const wr_stretch *s, double x, size_t hint, double N[4]);
/* A moving wheel's force spread on the w dofs of four nodes n0 .. n0+3 by
 * the cubic B-spline weights of its position in element n0 + 1 (twice
 * continuously differentiable in x: no excitation at the element passing
 * frequency).  x in [xn[1], xn[n_nodes-2]]; returns n0. */
size_t wr__stretch_spread(const wr_stretch *s, double x, size_t hint, double N[4]);
/* Static deflection at x of element e clamped at both nodes under a unit
 * force at x (m/N): what the nodal interpolation misses under a load. */
double wr__stretch_local_compliance(const wr_stretch *s, size_t e, double x);

/* stretch_model.c: M, C, K, branches, the effective matrix and its
 * factorisation. */
int wr__stretch_assemble(wr_stretch *s, wr_error *err);
/* The static stiffness (row-major 4 x 4, dofs w, theta of nodes e, e+1)
 * of element e. */
void wr__stretch_element_stiffness(const wr_stretch *s, size_t e, double K[16]);

/* stretch_kink.c: the rail's kink over a support that the spread force
 * misses, read from the support's force (the step: locate, then known
 * and cross into the contact equations, static into dc; predict into
 * the predictor's right-hand side, add after the contact, load_commit
 * into the next load vector; read for the wheel's rail). */
int wr__stretch_kink_setup(wr_stretch *s);
/* The support straddled by wheel w at x (spread weights already set):
 * kspr, kk, kc, and the columns of a new support; 0 or -1. */
int wr__stretch_kink_locate(wr_stretch *s, st_wheel *w, double x);
/* c F of the step without the wheels' forces' part (goes into A). */
double wr__stretch_kink_known(const wr_stretch *s, const st_wheel *w);
/* What the kink adds to B[i][j]. */
double wr__stretch_kink_cross(const wr_stretch *s, int i, int j);
/* keff c e^T col (K_eff^-1's column col) and k c e^T col (K^-1's): the
 * kink's part of the wheel's load vector S' = S + keff c e against a
 * column (the ballast gaps'). */
double wr__stretch_kink_on(const wr_stretch *s, const st_wheel *w, const double *col);
double wr__stretch_kink_static_on(const wr_stretch *s, const st_wheel *w, const double *col);
/* What the kink's static part takes off the static correction. */
double wr__stretch_kink_static(const wr_stretch *s, const st_wheel *w);
void wr__stretch_kink_predict(wr_stretch *s, double *rhs);
void wr__stretch_kink_add(wr_stretch *s, const st_wheel *w, double Q);
void wr__stretch_kink_load_commit(wr_stretch *s, double *p, const double *Q);
/* The shadow force G of spring i now (after the commit): the spring's
 * force is its law on the elongation less G (inline: every support's
 * force is read each step for the envelopes). */
static inline double wr__stretch_kink_shadow(const wr_stretch *s, size_t i)
{
    return s->kink_on && s->touched[i] ? s->kx[2 * s->n_spr + i] : 0.0;
}
/* c F now (after the commit): the wheel's rail's kink term. */
double wr__stretch_kink_read(const wr_stretch *s, const st_wheel *w);
/* A static start's shadow of wheel w (located) under Q, into the load p. */
void wr__stretch_kink_start(wr_stretch *s, const st_wheel *w, double Q, double *p);

/* stretch_nearfield.c: the compliance block C6 at the six dofs of a
 * wheel in element e (as stretch_step.c orders them) of the bare rail of
 * nodes e-2 .. e+3 clamped at its ends; 0, or -1 without a node to clamp
 * beyond the spread's. */
int wr__stretch_patch_block(const wr_stretch *s, size_t e, double C6[36]);
/* The low pass of the rest of the correction: ql_on, ql_a, ql_b. */
void wr__stretch_nearfield_setup(wr_stretch *s);

/* stretch_step.c: the start state (static or at rest). */
int wr__stretch_start(wr_stretch *s, wr_error *err);
/* Record the reported quantities in the envelopes. */
void wr__stretch_envelope_update(wr_stretch *s);
/* Force in spring i now (N, positive in compression; less its kink
 * shadow, stretch_kink.c). */
double wr__stretch_spring_force(const wr_stretch *s, size_t i);

/* stretch_gap.c: unilateral ballasts with a gap, out of Keff, their
 * forces solved with the wheels' contact each step. */
#define WR_STRETCH_MAX_GAPS 32
/* In assemble, before the factorisation: match the layout's gaps to their
 * sleepers, take each such ballast out of K_eff (its spring stays in K). */
int wr__stretch_gap_prepare(wr_stretch *s, const wr_finite_config *lay, wr_error *err);
/* At the end of the start: the columns, the static unilateral state of
 * the loaded track (loaded != 0), the wheels' rail in it. */
int wr__stretch_gap_start(wr_stretch *s, int loaded, wr_error *err);
/* The step's contact: wheels (A, B as contact() takes them) and ballasts
 * together; adds the ballasts' part to s->du.  0 or -1. */
int wr__stretch_gap_contact(wr_stretch *s, const double *A, double B[][WR_STRETCH_MAX_WHEELS],
                            double *Q, double *delta);
/* The ballast forces on the sleepers into a load vector p (at t_{n+1}). */
void wr__stretch_gap_load(const wr_stretch *s, double *p);
/* After the step's commit: the ballast surfaces and branches. */
void wr__stretch_gap_commit(wr_stretch *s);
/* stretch_vehicle.c: a vehicle (wr_vehicle_ops) above the wheels. */
/* In create, before the start: the checks and the static wheel loads. */
int wr__stretch_vehicle_setup(wr_stretch *s, wr_error *err);
/* After the start: the vehicle's own start on the wheels' state. */
int wr__stretch_vehicle_start(wr_stretch *s, wr_error *err);
/* The step's prediction: the vehicle's zhat and H replace the rigid
 * wheels' in A, B and zhat. */
int wr__stretch_vehicle_predict(wr_stretch *s, double *A, double B[][WR_STRETCH_MAX_WHEELS],
                                double *zhat);
/* Stage the vehicle's step end for Q (before the stretch commits), then
 * keep it and put its wheels into the wheel states (after). */
int wr__stretch_vehicle_correct(wr_stretch *s, const double *Q);
void wr__stretch_vehicle_commit(wr_stretch *s);

/* The force of spring i's unilateral ballast now (N, compression). */
double wr__stretch_gap_force(const wr_stretch *s, int gap);
/* What the gapped ballasts' static springs hold beyond the bilateral
 * springs K counts (J): sum of k (s^2 - u^2) / 2. */
double wr__stretch_gap_energy(const wr_stretch *s);
void wr__stretch_gap_free(wr_stretch *s);

#endif
