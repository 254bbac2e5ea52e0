/* cdef for libwr/include/wr_train.h: kernel set, vehicle, N-wheel stepper. */
typedef struct wr_kernel_set_config {
    double tolerance;
    int causal;
    int cross_precision;
} wr_kernel_set_config;
typedef enum wr_cross_precision {
    WR_CROSS_SINGLE = ..., WR_CROSS_DOUBLE = ..., WR_CROSS_INT16 = ...
} wr_cross_precision;
void wr_kernel_set_config_init(wr_kernel_set_config *cfg);
typedef struct wr_kernel_set wr_kernel_set;
wr_kernel_set *wr_kernel_set_create(const wr_track *track, const wr_kernel_config *kernel_cfg,
                                    int wheels, const double *offsets,
                                    const wr_kernel_set_config *set_cfg, wr_error *err);
wr_kernel_set *wr_kernel_set_from_tables(int wheels, const double *offsets, int phases,
                                         double dt, double step, const int *lag_first,
                                         const int *lags, const double *const *tables,
                                         wr_error *err);
void wr_kernel_set_destroy(wr_kernel_set *set);
int wr_kernel_set_wheels(const wr_kernel_set *set);
void wr_kernel_set_size(const wr_kernel_set *set, int *phases, int *lags, double *dt,
                        double *step);
double wr_kernel_set_offset(const wr_kernel_set *set, int i);
const double *wr_kernel_set_table(const wr_kernel_set *set, int i, int j, int *lag_first,
                                  int *lags);
int wr_kernel_set_cross_precision(const wr_kernel_set *set);
size_t wr_kernel_set_bytes(const wr_kernel_set *set);
const wr_kernel *wr_kernel_set_kernel(const wr_kernel_set *set);
typedef struct wr_vehicle_config {
    int dofs;
    int wheels;
    const double *mass;
    const double *damping;
    const double *stiffness;
    const double *force;
    const int *wheel_dof;
} wr_vehicle_config;
typedef struct wr_vehicle_ops wr_vehicle_ops;
typedef struct wr_vehicle_model {
    const wr_vehicle_ops *ops;
    void *content;
    int dofs, wheels;
    double dt;
} wr_vehicle_model;
int wr_vehicle_linear_model(const wr_vehicle_config *v, double dt, wr_vehicle_model *model,
                            wr_error *err);
#define WR_BUMP_STOPS_MAX ...
typedef struct wr_bump_stop {
    int dof_a, dof_b;
    double gap;
    double stiffness;
} wr_bump_stop;
int wr_vehicle_bumpstop_model(const wr_vehicle_config *v, int stops, const wr_bump_stop *stop,
                              double dt, wr_vehicle_model *model, wr_error *err);
void wr_vehicle_model_free(wr_vehicle_model *model);
typedef struct wr_train_config {
    const double *hertz;
    int start;
    int phase0;
} wr_train_config;
typedef struct wr_train wr_train;
int wr_train_dt_limit(const wr_kernel_set *set, const wr_vehicle_config *vehicle,
                      const wr_train_config *cfg, double *dt_max, wr_error *err);
wr_train *wr_train_create(const wr_kernel_set *set, const wr_vehicle_config *vehicle,
                          const wr_train_config *cfg, wr_error *err);
wr_train *wr_train_create_model(const wr_kernel_set *set, wr_vehicle_model *model,
                                const wr_train_config *cfg, wr_error *err);
void wr_train_destroy(wr_train *t);
const char *wr_train_errmsg(const wr_train *t);
int wr_train_wheels(const wr_train *t);
int wr_train_static_loads(const wr_train *t, double *loads);
int wr_train_step(wr_train *t, const double *r, double *out);
int wr_train_run(wr_train *t, size_t n, const double *r, double *force, double *rail,
                 double *wheel);
size_t wr_train_steps(const wr_train *t);
size_t wr_train_lost_steps(const wr_train *t, int i);
size_t wr_train_table_bytes(const wr_train *t);
int wr_train_vehicle_state(const wr_train *t, double *x, double *v);
int wr_passivity_margin(int wheels, size_t count, const double *A, double *margin,
                        wr_error *err);
int wr_kernel_set_passivity(const wr_kernel_set *set, wr_passivity *out, wr_error *err);
int wr_train_flags(const wr_train *t);
int wr_train_passivity(const wr_train *t, wr_passivity *out);
