/* cdef for libwr's excitation sources (libwr/include/wr_profile.h). */
typedef enum wr_source_kind {
    WR_SOURCE_FLAT = ...,
    WR_SOURCE_JOINT = ...,
    WR_SOURCE_STEP = ...,
    WR_SOURCE_DIP = ...,
    WR_SOURCE_MEASURED = ...
} wr_source_kind;
typedef enum wr_flat_shape { WR_FLAT_SHARP = ..., WR_FLAT_ROUNDED = ... } wr_flat_shape;
typedef enum wr_interp_method { WR_INTERP_LINEAR = ..., WR_INTERP_PCHIP = ... } wr_interp_method;
typedef enum wr_profile_side { WR_ON_RAIL = ..., WR_ON_WHEEL = ... } wr_profile_side;

typedef struct wr_source wr_source;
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
