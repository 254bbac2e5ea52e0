/* cdef for libwr's excitation sources (libwr/include/wr_source.h). */
typedef enum wr_source_kind {
    WR_SOURCE_FLAT = ...,
    WR_SOURCE_JOINT = ...,
    WR_SOURCE_STEP = ...,
    WR_SOURCE_DIP = ...,
    WR_SOURCE_MEASURED = ...
} wr_source_kind;
typedef enum wr_flat_shape { WR_FLAT_SHARP = ..., WR_FLAT_ROUNDED = ... } wr_flat_shape;
typedef enum wr_interp_method { WR_INTERP_LINEAR = ..., WR_INTERP_PCHIP = ... } wr_interp_method;
typedef enum wr_source_side { WR_ON_RAIL = ..., WR_ON_WHEEL = ..., WR_ON_EITHER = ... } wr_source_side;
#define WR_SOURCE_MAX_PARAMS ...
typedef enum wr_source_role {
    WR_SOURCE_PARAM_REAL = ...,
    WR_SOURCE_PARAM_INTEGER = ...,
    WR_SOURCE_PARAM_CHOICE = ...,
    WR_SOURCE_PARAM_POSITION = ...,
    WR_SOURCE_PARAM_RADIUS = ...
} wr_source_role;
typedef enum wr_source_rolled {
    WR_SOURCE_ROLLED_NEVER = ...,
    WR_SOURCE_RADIUS_NEEDED = ...,
    WR_SOURCE_RAW_DEFAULT = ...,
    WR_SOURCE_ROLLED_DEFAULT = ...
} wr_source_rolled;

typedef struct wr_source wr_source;
int wr_source_kind_count(void);
const char *wr_source_kind_name(int kind);
const char *wr_source_kind_summary(int kind);
int wr_source_kind_lookup(const char *name);
int wr_source_kind_borne(int kind);
int wr_source_kind_rolled(int kind);
int wr_source_kind_needs_points(int kind);
int wr_source_param_count(int kind);
const char *wr_source_param_name(int kind, int i);
const char *wr_source_param_unit(int kind, int i);
const char *wr_source_param_reason(int kind, int i);
int wr_source_param_role(int kind, int i);
double wr_source_param_default(int kind, int i);
int wr_source_param_range(int kind, int i, double *lo, double *hi, int *lo_open, int *hi_open);
int wr_source_param_index(int kind, const char *name);
wr_source *wr_source_create(int kind, const double *params, wr_error *err);
int wr_source_params(const wr_source *s, double *params);
wr_source *wr_source_flat_create(double length, double radius, int shape, double rounded_length,
                                 double position, wr_error *err);
wr_source *wr_source_joint_create(double angle, double length, double position, double radius,
                                  wr_error *err);
wr_source *wr_source_step_create(double height, double position, double radius, wr_error *err);
wr_source *wr_source_dip_create(double depth, double length, double position, double radius,
                                wr_error *err);
wr_source *wr_source_measured_create(size_t n, const double *x, const double *z, int method,
                                     int side, double position, double radius, wr_error *err);
void wr_source_destroy(wr_source *s);
int wr_source_kind_of(const wr_source *s);
int wr_source_sample(const wr_source *s, double x0, size_t n, double step, int add, double *out,
                     wr_error *err);
double wr_source_depth(const wr_source *s);
double wr_source_period(const wr_source *s);
int wr_source_extent(const wr_source *s, double *start, double *end);
int wr_source_flat_profile(const wr_source *s, size_t n, const double *u, double *out,
                           wr_error *err);
