! libwr.f90 -- Fortran 2008 interface to libwr's core API (iso_c_binding).
!
! Covers wr.h (status codes and messages, the attachment table, the track
! model, the exact periodic receptance and the reference methods), the kernel
! table and grid of wr_green.h / wr_kernel.h, the critical speed of
! wr_critical.h, the contact stepper of wr_contact.h, the excitation
! sources of wr_source.h and the N-wheel kernel set, vehicle and stepper of
! wr_train.h.  Every name,
! unit and convention is the C one; see the C headers for the documentation
! of each function.  This file is checked against the headers by
! libwr/fortran/check_interface.py (make test): the same struct fields in the
! same order with interoperable types, the same parameters for each
! function, the same constant values.
!
! Conventions of the binding:
!   - handles (wr_track *, wr_periodic *, wr_kernel *, wr_contact *) are
!     type(c_ptr); constructors return c_null_ptr on failure with err filled;
!   - a C pointer argument that may be NULL is type(c_ptr), value: pass
!     c_null_ptr, or c_loc(x) of a target array;
!   - other pointer arguments are Fortran arrays or scalars passed by
!     reference; complex results are interleaved real(c_double) arrays
!     (re, im), e.g. G(2) for one receptance;
!   - C strings (wr_strerror, wr_*_errmsg, wr_version, wr_attachment_*_name)
!     come back as type(c_ptr); wr_string() turns one into a Fortran string,
!     and wr_error_message() reads a wr_error.  Strings passed to C (names,
!     paths) must end in c_null_char: wr_cstring() adds it, e.g.
!     st = wr_attachment_set(a, wr_cstring('k_pad'), 300e6_c_double).
!
! Track configurations own their attachments.  wr_track_config%attachments
! is a C pointer to n_attachments entries: when capacity > 0 the library
! allocated them (wr_track_config_paper, _add, _copy, wr_track_get_config)
! and the configuration must be released with wr_track_config_free(cfg) once
! it is no longer needed (after wr_track_create, which copies it).  Do not
! copy such a configuration with `=` (two owners, a double free): use
! wr_track_config_copy.  To read or change its attachments use
! wr_track_config_attachments(cfg) (a Fortran pointer to all of them, valid
! until the next call that changes cfg) or wr_track_config_attachment(cfg,
! i, a) (a copy of one); a measured attachment's table is read with
! wr_attachment_points(a).  Indices: Fortran helpers count from 1, the C
! functions (wr_track_attachment_stiffness, ...) from 0.
!
! Build: compile this file with your program, e.g.
!   gfortran -std=f2008 libwr.f90 prog.f90 $(pkg-config --libs libwr)
! (installed as <includedir>/libwr/libwr.f90; CMake: ${libwr_FORTRAN_SOURCE}).
module libwr
  use, intrinsic :: iso_c_binding
  implicit none

  ! ---------------------------------------------------------------- constants
  ! (no version constants: the version is kept in wr.h only; call wr_version())
  ! enum wr_status
  integer(c_int), parameter :: WR_OK = 0, WR_INFO_CONTACT_LOST = 1, WR_INFO_NEAR_CRITICAL = 2, &
                               WR_INFO_NOT_PASSIVE = 4, WR_INFO_SELF_EXCITED = 8, &
                               WR_EINVAL = -1, WR_ENOMEM = -2, WR_ESINGULAR = -3, WR_ENOTREADY = -4, &
                               WR_EINTERNAL = -5, WR_EIO = -6, WR_EUNAVAILABLE = -7
  integer(c_int), parameter :: WR_ERRMSG_SIZE = 256
  ! enum wr_attachment_kind
  integer(c_int), parameter :: WR_ATTACH_SPRING = 0, WR_ATTACH_OSCILLATOR = 1, &
                               WR_ATTACH_SLEEPER = 2, WR_ATTACH_DAMPER = 3, &
                               WR_ATTACH_MEASURED = 4
  integer(c_int), parameter :: WR_ATTACHMENT_MAX_PARAMS = 16
  integer(c_int), parameter :: WR_ATTACHMENT_MAX_SPRINGS = 4
  ! enum wr_law_type
  integer(c_int), parameter :: WR_LAW_HYSTERETIC = 0, WR_LAW_VISCOUS = 1, WR_LAW_PRONY = 2, &
                               WR_LAW_ZENER = 3
  integer(c_int), parameter :: WR_LAW_MAX_PARAMS = 4, WR_LAW_MAX_BRANCHES = 16
  ! enum wr_pad
  integer(c_int), parameter :: WR_PAD_STIFF = 0, WR_PAD_SOFT = 1
  ! enum wr_start
  integer(c_int), parameter :: WR_START_STATIC = 0, WR_START_REST = 1
  integer(c_int), parameter :: WR_CROSS_SINGLE = 0, WR_CROSS_DOUBLE = 1, WR_CROSS_INT16 = 2
  ! wr_source.h: enum wr_source_kind, wr_flat_shape, wr_interp_method, wr_source_side,
  ! wr_source_role, wr_source_rolled (the table holds more kinds than the enum)
  integer(c_int), parameter :: WR_SOURCE_FLAT = 0, WR_SOURCE_JOINT = 1, WR_SOURCE_STEP = 2, &
                               WR_SOURCE_DIP = 3, WR_SOURCE_MEASURED = 4
  integer(c_int), parameter :: WR_FLAT_SHARP = 0, WR_FLAT_ROUNDED = 1
  integer(c_int), parameter :: WR_INTERP_LINEAR = 0, WR_INTERP_PCHIP = 1
  integer(c_int), parameter :: WR_ON_RAIL = 0, WR_ON_WHEEL = 1, WR_ON_EITHER = 2
  integer(c_int), parameter :: WR_SOURCE_PARAM_REAL = 0, WR_SOURCE_PARAM_INTEGER = 1, &
                               WR_SOURCE_PARAM_CHOICE = 2, WR_SOURCE_PARAM_POSITION = 3, &
                               WR_SOURCE_PARAM_RADIUS = 4
  integer(c_int), parameter :: WR_SOURCE_ROLLED_NEVER = -2, WR_SOURCE_RADIUS_NEEDED = -1, &
                               WR_SOURCE_RAW_DEFAULT = 0, WR_SOURCE_ROLLED_DEFAULT = 1

  ! ---------------------------------------------------------------- structs
  type, bind(c) :: wr_error
    integer(c_int) :: status
    character(kind=c_char) :: message(WR_ERRMSG_SIZE)
  end type wr_error

  ! a damping law (wr.h); a zeroed law (wr_law_make_hysteretic()) is hysteretic.
  ! prony branch j: strength k_branch(j) N/m, relaxation time tau_branch(j) s
  type, bind(c) :: wr_law
    integer(c_int) :: type = 0
    integer(c_int) :: n_branches = 0
    real(c_double) :: param(WR_LAW_MAX_PARAMS) = 0
    real(c_double) :: k_branch(WR_LAW_MAX_BRANCHES) = 0
    real(c_double) :: tau_branch(WR_LAW_MAX_BRANCHES) = 0
    integer(c_int) :: lossless = 0
  end type wr_law

  type, bind(c) :: wr_rail
    real(c_double) :: E, G, rho, area, second_moment, kappa, eta
    type(wr_law) :: law
  end type wr_rail

  ! param(i + 1) is parameter i of the kind (wr_attachment_param_name(kind, i));
  ! points: a C pointer to 3 n_points values (wr_attachment_points reads them)
  type, bind(c) :: wr_attachment
    integer(c_int) :: kind
    real(c_double) :: x
    real(c_double) :: param(WR_ATTACHMENT_MAX_PARAMS)
    integer(c_size_t) :: n_points
    type(c_ptr) :: points
    type(wr_law) :: law(WR_ATTACHMENT_MAX_SPRINGS)
  end type wr_attachment

  ! attachments: a C pointer to n_attachments entries, owned when capacity > 0
  ! (see the top of this file: release with wr_track_config_free)
  type, bind(c) :: wr_track_config
    type(wr_rail) :: rail
    real(c_double) :: bay
    integer(c_int) :: n_attachments
    type(c_ptr) :: attachments
    integer(c_int) :: capacity
  end type wr_track_config

  type, bind(c) :: wr_grid_config
    real(c_double) :: period, f_max, alpha
  end type wr_grid_config

  type, bind(c) :: wr_kernel_config
    real(c_double) :: speed, step, memory
    integer(c_int) :: adjust_step, threads
    type(wr_grid_config) :: grid
    real(c_double) :: phase_spacing
    integer(c_int) :: builtin_product
  end type wr_kernel_config

  type, bind(c) :: wr_contact_config
    real(c_double) :: wheel_mass, hertz, load
    integer(c_int) :: start, phase0
  end type wr_contact_config

  ! wr_train.h: pointers are c_loc of target arrays (read during create only)
  type, bind(c) :: wr_kernel_set_config
    real(c_double) :: tolerance
    integer(c_int) :: causal
    integer(c_int) :: cross_precision
  end type wr_kernel_set_config

  type, bind(c) :: wr_vehicle_config
    integer(c_int) :: dofs, wheels
    type(c_ptr) :: mass, damping, stiffness, force, wheel_dof
  end type wr_vehicle_config

  type, bind(c) :: wr_passivity
    real(c_double) :: margin, frequency, relative, band
  end type wr_passivity

  type, bind(c) :: wr_train_config
    type(c_ptr) :: hertz
    integer(c_int) :: start, phase0
  end type wr_train_config

  ! a vehicle model: operations and content are the library's (or a C user's)
  type, bind(c) :: wr_vehicle_model
    type(c_ptr) :: ops, content
    integer(c_int) :: dofs, wheels
    real(c_double) :: dt
  end type wr_vehicle_model

  type, bind(c) :: wr_bump_stop
    integer(c_int) :: dof_a, dof_b
    real(c_double) :: gap, stiffness
  end type wr_bump_stop

  ! ---------------------------------------------------------------- functions
  interface
    ! wr.h: version, status and messages
    function wr_version() bind(c, name="wr_version")
      import :: c_ptr
      type(c_ptr) :: wr_version
    end function wr_version

    function wr_strerror(status) bind(c, name="wr_strerror")
      import :: c_ptr, c_int
      integer(c_int), value :: status
      type(c_ptr) :: wr_strerror
    end function wr_strerror

    ! wr.h: the attachment table (kinds, their parameters and table columns)
    function wr_attachment_kind_count() bind(c, name="wr_attachment_kind_count")
      import :: c_int
      integer(c_int) :: wr_attachment_kind_count
    end function wr_attachment_kind_count

    function wr_attachment_kind_name(kind) bind(c, name="wr_attachment_kind_name")
      import :: c_int, c_ptr
      integer(c_int), value :: kind
      type(c_ptr) :: wr_attachment_kind_name
    end function wr_attachment_kind_name

    function wr_attachment_kind_lookup(name) bind(c, name="wr_attachment_kind_lookup")
      import :: c_char, c_int
      character(kind=c_char), intent(in) :: name(*)
      integer(c_int) :: wr_attachment_kind_lookup
    end function wr_attachment_kind_lookup

    function wr_rail_param_count() bind(c, name="wr_rail_param_count")
      import :: c_int
      integer(c_int) :: wr_rail_param_count
    end function wr_rail_param_count

    function wr_rail_param_name(i) bind(c, name="wr_rail_param_name")
      import :: c_int, c_ptr
      integer(c_int), value :: i
      type(c_ptr) :: wr_rail_param_name
    end function wr_rail_param_name

    function wr_rail_param_unit(i) bind(c, name="wr_rail_param_unit")
      import :: c_int, c_ptr
      integer(c_int), value :: i
      type(c_ptr) :: wr_rail_param_unit
    end function wr_rail_param_unit

    function wr_rail_param_range(i, lo, hi) bind(c, name="wr_rail_param_range")
      import :: c_int, c_double
      integer(c_int), value :: i
      real(c_double), intent(out) :: lo, hi
      integer(c_int) :: wr_rail_param_range
    end function wr_rail_param_range

    function wr_attachment_param_count(kind) bind(c, name="wr_attachment_param_count")
      import :: c_int
      integer(c_int), value :: kind
      integer(c_int) :: wr_attachment_param_count
    end function wr_attachment_param_count

    function wr_attachment_param_name(kind, i) bind(c, name="wr_attachment_param_name")
      import :: c_int, c_ptr
      integer(c_int), value :: kind, i
      type(c_ptr) :: wr_attachment_param_name
    end function wr_attachment_param_name

    function wr_attachment_param_unit(kind, i) bind(c, name="wr_attachment_param_unit")
      import :: c_int, c_ptr
      integer(c_int), value :: kind, i
      type(c_ptr) :: wr_attachment_param_unit
    end function wr_attachment_param_unit

    function wr_attachment_param_range(kind, i, lo, hi, lo_inclusive) &
        bind(c, name="wr_attachment_param_range")
      import :: c_int, c_double
      integer(c_int), value :: kind, i
      real(c_double), intent(out) :: lo, hi
      integer(c_int), intent(out) :: lo_inclusive
      integer(c_int) :: wr_attachment_param_range
    end function wr_attachment_param_range

    function wr_attachment_param_index(kind, name) bind(c, name="wr_attachment_param_index")
      import :: c_int, c_char
      integer(c_int), value :: kind
      character(kind=c_char), intent(in) :: name(*)
      integer(c_int) :: wr_attachment_param_index
    end function wr_attachment_param_index

    function wr_attachment_column_count(kind) bind(c, name="wr_attachment_column_count")
      import :: c_int
      integer(c_int), value :: kind
      integer(c_int) :: wr_attachment_column_count
    end function wr_attachment_column_count

    function wr_attachment_column_name(kind, j) bind(c, name="wr_attachment_column_name")
      import :: c_int, c_ptr
      integer(c_int), value :: kind, j
      type(c_ptr) :: wr_attachment_column_name
    end function wr_attachment_column_name

    function wr_attachment_column_unit(kind, j) bind(c, name="wr_attachment_column_unit")
      import :: c_int, c_ptr
      integer(c_int), value :: kind, j
      type(c_ptr) :: wr_attachment_column_unit
    end function wr_attachment_column_unit

    function wr_attachment_mass_count(kind) bind(c, name="wr_attachment_mass_count")
      import :: c_int
      integer(c_int), value :: kind
      integer(c_int) :: wr_attachment_mass_count
    end function wr_attachment_mass_count

    function wr_attachment_spring_count(kind) bind(c, name="wr_attachment_spring_count")
      import :: c_int
      integer(c_int), value :: kind
      integer(c_int) :: wr_attachment_spring_count
    end function wr_attachment_spring_count

    function wr_attachment_spring_name(kind, s) bind(c, name="wr_attachment_spring_name")
      import :: c_int, c_ptr
      integer(c_int), value :: kind, s
      type(c_ptr) :: wr_attachment_spring_name
    end function wr_attachment_spring_name

    function wr_attachment_spring_index(kind, name) bind(c, name="wr_attachment_spring_index")
      import :: c_int, c_char
      integer(c_int), value :: kind
      character(kind=c_char), intent(in) :: name(*)
      integer(c_int) :: wr_attachment_spring_index
    end function wr_attachment_spring_index

    function wr_attachment_spring_params(kind, s, k_index, eta_index) &
        bind(c, name="wr_attachment_spring_params")
      import :: c_int
      integer(c_int), value :: kind, s
      integer(c_int), intent(out) :: k_index, eta_index
      integer(c_int) :: wr_attachment_spring_params
    end function wr_attachment_spring_params

    ! damping laws (a spring's law is a%law(s + 1), the rail's rail%law)
    function wr_law_count() bind(c, name="wr_law_count")
      import :: c_int
      integer(c_int) :: wr_law_count
    end function wr_law_count

    function wr_law_name(type) bind(c, name="wr_law_name")
      import :: c_int, c_ptr
      integer(c_int), value :: type
      type(c_ptr) :: wr_law_name
    end function wr_law_name

    function wr_law_lookup(name) bind(c, name="wr_law_lookup")
      import :: c_int, c_char
      character(kind=c_char), intent(in) :: name(*)
      integer(c_int) :: wr_law_lookup
    end function wr_law_lookup

    function wr_law_param_count(type) bind(c, name="wr_law_param_count")
      import :: c_int
      integer(c_int), value :: type
      integer(c_int) :: wr_law_param_count
    end function wr_law_param_count

    function wr_law_param_name(type, i) bind(c, name="wr_law_param_name")
      import :: c_int, c_ptr
      integer(c_int), value :: type, i
      type(c_ptr) :: wr_law_param_name
    end function wr_law_param_name

    function wr_law_param_unit(type, i) bind(c, name="wr_law_param_unit")
      import :: c_int, c_ptr
      integer(c_int), value :: type, i
      type(c_ptr) :: wr_law_param_unit
    end function wr_law_param_unit

    function wr_law_column_count(type) bind(c, name="wr_law_column_count")
      import :: c_int
      integer(c_int), value :: type
      integer(c_int) :: wr_law_column_count
    end function wr_law_column_count

    function wr_law_column_name(type, j) bind(c, name="wr_law_column_name")
      import :: c_int, c_ptr
      integer(c_int), value :: type, j
      type(c_ptr) :: wr_law_column_name
    end function wr_law_column_name

    function wr_law_column_unit(type, j) bind(c, name="wr_law_column_unit")
      import :: c_int, c_ptr
      integer(c_int), value :: type, j
      type(c_ptr) :: wr_law_column_unit
    end function wr_law_column_unit

    function wr_law_make_hysteretic() bind(c, name="wr_law_make_hysteretic")
      import :: wr_law
      type(wr_law) :: wr_law_make_hysteretic
    end function wr_law_make_hysteretic

    function wr_law_make_viscous(c) bind(c, name="wr_law_make_viscous")
      import :: wr_law, c_double
      real(c_double), value :: c
      type(wr_law) :: wr_law_make_viscous
    end function wr_law_make_viscous

    function wr_law_make_zener(k_inf, tau, alpha) bind(c, name="wr_law_make_zener")
      import :: wr_law, c_double
      real(c_double), value :: k_inf, tau, alpha
      type(wr_law) :: wr_law_make_zener
    end function wr_law_make_zener

    function wr_law_make_prony(law, n, k, tau) bind(c, name="wr_law_make_prony")
      import :: wr_law, c_int, c_double
      type(wr_law), intent(out) :: law
      integer(c_int), value :: n
      real(c_double), intent(in) :: k(*), tau(*)
      integer(c_int) :: wr_law_make_prony
    end function wr_law_make_prony

    function wr_law_check(law, k, where, err) bind(c, name="wr_law_check")
      import :: wr_law, c_double, c_char, wr_error, c_int
      type(wr_law), intent(in) :: law
      real(c_double), value :: k
      character(kind=c_char), intent(in) :: where(*)
      type(wr_error), intent(out) :: err
      integer(c_int) :: wr_law_check
    end function wr_law_check

    function wr_law_stiffness(law, k, eta, omega, out) bind(c, name="wr_law_stiffness")
      import :: wr_law, c_double, c_int
      type(wr_law), intent(in) :: law
      real(c_double), value :: k, eta, omega
      real(c_double), intent(out) :: out(2)
      integer(c_int) :: wr_law_stiffness
    end function wr_law_stiffness

    ! f_ref = 0: the band's geometric centre; ripple: pass a real (always written)
    function wr_law_constant_loss(k, eta, f_lo, f_hi, f_ref, law, k0, ripple, err) &
        bind(c, name="wr_law_constant_loss")
      import :: wr_law, c_double, wr_error, c_int
      real(c_double), value :: k, eta, f_lo, f_hi, f_ref
      type(wr_law), intent(out) :: law
      real(c_double), intent(out) :: k0, ripple
      type(wr_error), intent(out) :: err
      integer(c_int) :: wr_law_constant_loss
    end function wr_law_constant_loss

    function wr_attachment_make(kind, x) bind(c, name="wr_attachment_make")
      import :: wr_attachment, c_int, c_double
      integer(c_int), value :: kind
      real(c_double), value :: x
      type(wr_attachment) :: wr_attachment_make
    end function wr_attachment_make

    ! name: wr_cstring('k_pad')
    function wr_attachment_set(a, name, value) bind(c, name="wr_attachment_set")
      import :: wr_attachment, c_char, c_double, c_int
      type(wr_attachment), intent(inout) :: a
      character(kind=c_char), intent(in) :: name(*)
      real(c_double), value :: value
      integer(c_int) :: wr_attachment_set
    end function wr_attachment_set

    function wr_attachment_get(a, name, value) bind(c, name="wr_attachment_get")
      import :: wr_attachment, c_char, c_double, c_int
      type(wr_attachment), intent(in) :: a
      character(kind=c_char), intent(in) :: name(*)
      real(c_double), intent(out) :: value
      integer(c_int) :: wr_attachment_get
    end function wr_attachment_get

    ! where: a message prefix, wr_cstring('') for none
    function wr_attachment_check(a, where, err) bind(c, name="wr_attachment_check")
      import :: wr_attachment, c_char, wr_error, c_int
      type(wr_attachment), intent(in) :: a
      character(kind=c_char), intent(in) :: where(*)
      type(wr_error), intent(out) :: err
      integer(c_int) :: wr_attachment_check
    end function wr_attachment_check

    function wr_attachment_stiffness(a, omega, out) bind(c, name="wr_attachment_stiffness")
      import :: wr_attachment, c_double, c_int
      type(wr_attachment), intent(in) :: a
      real(c_double), value :: omega
      real(c_double), intent(out) :: out(2)
      integer(c_int) :: wr_attachment_stiffness
    end function wr_attachment_stiffness

    subroutine wr_track_config_init(cfg) bind(c, name="wr_track_config_init")
      import :: wr_track_config
      type(wr_track_config), intent(out) :: cfg
    end subroutine wr_track_config_init

    function wr_track_config_paper(cfg, pad, bay, dampers) bind(c, name="wr_track_config_paper")
      import :: wr_track_config, c_int, c_double
      type(wr_track_config), intent(inout) :: cfg
      integer(c_int), value :: pad
      real(c_double), value :: bay
      integer(c_int), value :: dampers
      integer(c_int) :: wr_track_config_paper
    end function wr_track_config_paper

    function wr_track_config_add(cfg, a) bind(c, name="wr_track_config_add")
      import :: wr_track_config, wr_attachment, c_int
      type(wr_track_config), intent(inout) :: cfg
      type(wr_attachment), intent(in) :: a
      integer(c_int) :: wr_track_config_add
    end function wr_track_config_add

    function wr_attachment_sleeper(x, k_pad, eta_pad, m_sleeper, k_ballast, eta_ballast) &
        bind(c, name="wr_attachment_sleeper")
      import :: wr_attachment, c_double
      real(c_double), value :: x, k_pad, eta_pad, m_sleeper, k_ballast, eta_ballast
      type(wr_attachment) :: wr_attachment_sleeper
    end function wr_attachment_sleeper

    function wr_attachment_damper(x, k1, eta1, m1, k2, eta2, m2) bind(c, name="wr_attachment_damper")
      import :: wr_attachment, c_double
      real(c_double), value :: x, k1, eta1, m1, k2, eta2, m2
      type(wr_attachment) :: wr_attachment_damper
    end function wr_attachment_damper

    function wr_attachment_spring(x, k, eta) bind(c, name="wr_attachment_spring")
      import :: wr_attachment, c_double
      real(c_double), value :: x, k, eta
      type(wr_attachment) :: wr_attachment_spring
    end function wr_attachment_spring

    function wr_attachment_oscillator(x, k, eta, m) bind(c, name="wr_attachment_oscillator")
      import :: wr_attachment, c_double
      real(c_double), value :: x, k, eta, m
      type(wr_attachment) :: wr_attachment_oscillator
    end function wr_attachment_oscillator

    ! points is not copied (wr_track_config_add copies it): pass c_loc of a
    ! target array pts(3, n_points) (row i: pts(:, i) = freq, k_real, k_imag)
    ! that outlives the attachment
    function wr_attachment_measured(x, n_points, points) bind(c, name="wr_attachment_measured")
      import :: wr_attachment, c_double, c_size_t, c_ptr
      real(c_double), value :: x
      integer(c_size_t), value :: n_points
      type(c_ptr), value :: points
      type(wr_attachment) :: wr_attachment_measured
    end function wr_attachment_measured

    ! the causal twin, in place (cfg then owns its attachments: release it
    ! with wr_track_config_free); f_ref = 0: the band's geometric centre
    function wr_track_config_make_causal(cfg, f_lo, f_hi, f_ref, err) &
        bind(c, name="wr_track_config_make_causal")
      import :: wr_track_config, c_double, wr_error, c_int
      type(wr_track_config), intent(inout) :: cfg
      real(c_double), value :: f_lo, f_hi, f_ref
      type(wr_error), intent(out) :: err
      integer(c_int) :: wr_track_config_make_causal
    end function wr_track_config_make_causal

    ! dst becomes an owning copy: release it with wr_track_config_free
    function wr_track_config_copy(dst, src) bind(c, name="wr_track_config_copy")
      import :: wr_track_config, c_int
      type(wr_track_config), intent(out) :: dst
      type(wr_track_config), intent(in) :: src
      integer(c_int) :: wr_track_config_copy
    end function wr_track_config_copy

    subroutine wr_track_config_free(cfg) bind(c, name="wr_track_config_free")
      import :: wr_track_config
      type(wr_track_config), intent(inout) :: cfg
    end subroutine wr_track_config_free

    function wr_track_config_check(cfg, err) bind(c, name="wr_track_config_check")
      import :: wr_track_config, wr_error, c_int
      type(wr_track_config), intent(in) :: cfg
      type(wr_error), intent(out) :: err
      integer(c_int) :: wr_track_config_check
    end function wr_track_config_check

    function wr_track_create(cfg, err) bind(c, name="wr_track_create")
      import :: wr_track_config, wr_error, c_ptr
      type(wr_track_config), intent(in) :: cfg
      type(wr_error), intent(out) :: err
      type(c_ptr) :: wr_track_create
    end function wr_track_create

    subroutine wr_track_destroy(track) bind(c, name="wr_track_destroy")
      import :: c_ptr
      type(c_ptr), value :: track
    end subroutine wr_track_destroy

    ! cfg becomes an owning copy: release it with wr_track_config_free
    function wr_track_get_config(track, cfg) bind(c, name="wr_track_get_config")
      import :: c_ptr, wr_track_config, c_int
      type(c_ptr), value :: track
      type(wr_track_config), intent(out) :: cfg
      integer(c_int) :: wr_track_get_config
    end function wr_track_get_config

    function wr_track_attachment_stiffness(track, index, omega, out) &
        bind(c, name="wr_track_attachment_stiffness")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: track
      integer(c_int), value :: index
      real(c_double), value :: omega
      real(c_double), intent(out) :: out(2)
      integer(c_int) :: wr_track_attachment_stiffness
    end function wr_track_attachment_stiffness

    ! wr.h: exact receptance of the infinite periodic track
    function wr_periodic_create(track, err) bind(c, name="wr_periodic_create")
      import :: c_ptr, wr_error
      type(c_ptr), value :: track
      type(wr_error), intent(out) :: err
      type(c_ptr) :: wr_periodic_create
    end function wr_periodic_create

    subroutine wr_periodic_destroy(p) bind(c, name="wr_periodic_destroy")
      import :: c_ptr
      type(c_ptr), value :: p
    end subroutine wr_periodic_destroy

    function wr_periodic_errmsg(p) bind(c, name="wr_periodic_errmsg")
      import :: c_ptr
      type(c_ptr), value :: p
      type(c_ptr) :: wr_periodic_errmsg
    end function wr_periodic_errmsg

    function wr_periodic_set_omega(p, omega) bind(c, name="wr_periodic_set_omega")
      import :: c_ptr, c_double, c_int
      type(c_ptr), value :: p
      real(c_double), value :: omega
      integer(c_int) :: wr_periodic_set_omega
    end function wr_periodic_set_omega

    function wr_periodic_bloch(p, lambda) bind(c, name="wr_periodic_bloch")
      import :: c_ptr, c_double, c_int
      type(c_ptr), value :: p
      real(c_double), intent(out) :: lambda(8)
      integer(c_int) :: wr_periodic_bloch
    end function wr_periodic_bloch

    function wr_periodic_bloch_log(p, loglam) bind(c, name="wr_periodic_bloch_log")
      import :: c_ptr, c_double, c_int
      type(c_ptr), value :: p
      real(c_double), intent(out) :: loglam(8)
      integer(c_int) :: wr_periodic_bloch_log
    end function wr_periodic_bloch_log

    function wr_periodic_transfer(p, T) bind(c, name="wr_periodic_transfer")
      import :: c_ptr, c_double, c_int
      type(c_ptr), value :: p
      real(c_double), intent(out) :: T(32)
      integer(c_int) :: wr_periodic_transfer
    end function wr_periodic_transfer

    function wr_periodic_set_source(p, xi) bind(c, name="wr_periodic_set_source")
      import :: c_ptr, c_double, c_int
      type(c_ptr), value :: p
      real(c_double), value :: xi
      integer(c_int) :: wr_periodic_set_source
    end function wr_periodic_set_source

    ! theta may be NULL: c_null_ptr or c_loc(theta_array)
    function wr_periodic_eval(p, n, x, w, theta) bind(c, name="wr_periodic_eval")
      import :: c_ptr, c_size_t, c_double, c_int
      type(c_ptr), value :: p
      integer(c_size_t), value :: n
      real(c_double), intent(in) :: x(*)
      real(c_double), intent(out) :: w(*)
      type(c_ptr), value :: theta
      integer(c_int) :: wr_periodic_eval
    end function wr_periodic_eval

    function wr_periodic_receptance(p, nf, omega, np, x, xi, out, theta) &
        bind(c, name="wr_periodic_receptance")
      import :: c_ptr, c_size_t, c_double, c_int
      type(c_ptr), value :: p
      integer(c_size_t), value :: nf
      real(c_double), intent(in) :: omega(*)
      integer(c_size_t), value :: np
      real(c_double), intent(in) :: x(*), xi(*)
      real(c_double), intent(out) :: out(*)
      type(c_ptr), value :: theta
      integer(c_int) :: wr_periodic_receptance
    end function wr_periodic_receptance

    ! wr.h: independent references
    function wr_rail_free_receptance(rail, kf, etaf, omega, n, dx, w, theta, err) &
        bind(c, name="wr_rail_free_receptance")
      import :: wr_rail, c_double, c_size_t, c_ptr, wr_error, c_int
      type(wr_rail), intent(in) :: rail
      real(c_double), value :: kf, etaf, omega
      integer(c_size_t), value :: n
      real(c_double), intent(in) :: dx(*)
      real(c_double), intent(out) :: w(*)
      type(c_ptr), value :: theta
      type(wr_error), intent(out) :: err
      integer(c_int) :: wr_rail_free_receptance
    end function wr_rail_free_receptance

    function wr_row_receptance(track, n_cells, omega, xi, n, x, w, err) &
        bind(c, name="wr_row_receptance")
      import :: c_ptr, c_int, c_double, c_size_t, wr_error
      type(c_ptr), value :: track
      integer(c_int), value :: n_cells
      real(c_double), value :: omega, xi
      integer(c_size_t), value :: n
      real(c_double), intent(in) :: x(*)
      real(c_double), intent(out) :: w(*)
      type(wr_error), intent(out) :: err
      integer(c_int) :: wr_row_receptance
    end function wr_row_receptance

    ! the moving-wheel kernel table
    subroutine wr_grid_config_init(cfg) bind(c, name="wr_grid_config_init")
      import :: wr_grid_config
      type(wr_grid_config), intent(out) :: cfg
    end subroutine wr_grid_config_init

    subroutine wr_kernel_config_init(cfg) bind(c, name="wr_kernel_config_init")
      import :: wr_kernel_config
      type(wr_kernel_config), intent(out) :: cfg
    end subroutine wr_kernel_config_init

    function wr_kernel_auto_period(memory) bind(c, name="wr_kernel_auto_period")
      import :: c_double
      real(c_double), value :: memory
      real(c_double) :: wr_kernel_auto_period
    end function wr_kernel_auto_period

    function wr_kernel_create(track, cfg, err) bind(c, name="wr_kernel_create")
      import :: c_ptr, wr_kernel_config, wr_error
      type(c_ptr), value :: track
      type(wr_kernel_config), intent(in) :: cfg
      type(wr_error), intent(out) :: err
      type(c_ptr) :: wr_kernel_create
    end function wr_kernel_create

    subroutine wr_kernel_destroy(k) bind(c, name="wr_kernel_destroy")
      import :: c_ptr
      type(c_ptr), value :: k
    end subroutine wr_kernel_destroy

    ! the Bloch data shared by the kernels of several speeds (wr_kernel.h)
    function wr_kernel_waves_create(track, cfg, err) bind(c, name="wr_kernel_waves_create")
      import :: c_ptr, wr_kernel_config, wr_error
      type(c_ptr), value :: track
      type(wr_kernel_config), intent(in) :: cfg
      type(wr_error), intent(out) :: err
      type(c_ptr) :: wr_kernel_waves_create
    end function wr_kernel_waves_create

    subroutine wr_kernel_waves_destroy(waves) bind(c, name="wr_kernel_waves_destroy")
      import :: c_ptr
      type(c_ptr), value :: waves
    end subroutine wr_kernel_waves_destroy

    function wr_kernel_waves_bytes(waves) bind(c, name="wr_kernel_waves_bytes")
      import :: c_ptr, c_size_t
      type(c_ptr), value :: waves
      integer(c_size_t) :: wr_kernel_waves_bytes
    end function wr_kernel_waves_bytes

    function wr_kernel_create_with(track, waves, cfg, err) bind(c, name="wr_kernel_create_with")
      import :: c_ptr, wr_kernel_config, wr_error
      type(c_ptr), value :: track, waves
      type(wr_kernel_config), intent(in) :: cfg
      type(wr_error), intent(out) :: err
      type(c_ptr) :: wr_kernel_create_with
    end function wr_kernel_create_with

    subroutine wr_kernel_size(k, phases, lags, dt, step) bind(c, name="wr_kernel_size")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: k
      integer(c_int), intent(out) :: phases, lags
      real(c_double), intent(out) :: dt, step
    end subroutine wr_kernel_size

    ! row-major [P][M+1] in C: c_f_pointer(wr_kernel_table(k), tab, [lags, phases])
    ! gives tab(lag + 1, phase + 1)
    function wr_kernel_table(k) bind(c, name="wr_kernel_table")
      import :: c_ptr
      type(c_ptr), value :: k
      type(c_ptr) :: wr_kernel_table
    end function wr_kernel_table

    ! 0 for a kernel from a table (unknown)
    function wr_kernel_critical_speed(k) bind(c, name="wr_kernel_critical_speed")
      import :: c_ptr, c_double
      type(c_ptr), value :: k
      real(c_double) :: wr_kernel_critical_speed
    end function wr_kernel_critical_speed

    subroutine wr_kernel_get_config(k, cfg) bind(c, name="wr_kernel_get_config")
      import :: c_ptr, wr_kernel_config
      type(c_ptr), value :: k
      type(wr_kernel_config), intent(out) :: cfg
    end subroutine wr_kernel_get_config

    ! wr_critical.h: f_hz may be NULL: c_null_ptr or c_loc(f)
    function wr_track_critical_speed(track, v_cr, f_hz, err) bind(c, name="wr_track_critical_speed")
      import :: c_ptr, c_double, wr_error, c_int
      type(c_ptr), value :: track
      real(c_double), intent(out) :: v_cr
      type(c_ptr), value :: f_hz
      type(wr_error), intent(out) :: err
      integer(c_int) :: wr_track_critical_speed
    end function wr_track_critical_speed

    ! wr_contact.h: the contact stepper
    subroutine wr_contact_config_init(cfg) bind(c, name="wr_contact_config_init")
      import :: wr_contact_config
      type(wr_contact_config), intent(out) :: cfg
    end subroutine wr_contact_config_init

    ! kernel may be c_null_ptr (the rigid-rail bound)
    function wr_contact_dt_limit(kernel, cfg, dt_max, err) bind(c, name="wr_contact_dt_limit")
      import :: c_ptr, wr_contact_config, c_double, wr_error, c_int
      type(c_ptr), value :: kernel
      type(wr_contact_config), intent(in) :: cfg
      real(c_double), intent(out) :: dt_max
      type(wr_error), intent(out) :: err
      integer(c_int) :: wr_contact_dt_limit
    end function wr_contact_dt_limit

    ! a step to build the next kernel with when this kernel's dt exceeds the
    ! limit (the limit with the rail as an added mass); check it again
    function wr_contact_dt_guess(kernel, cfg, dt_next, err) bind(c, name="wr_contact_dt_guess")
      import :: c_ptr, wr_contact_config, c_double, wr_error, c_int
      type(c_ptr), value :: kernel
      type(wr_contact_config), intent(in) :: cfg
      real(c_double), intent(out) :: dt_next
      type(wr_error), intent(out) :: err
      integer(c_int) :: wr_contact_dt_guess
    end function wr_contact_dt_guess

    function wr_kernel_from_table(phases, lags, dt, step, table, err) &
        bind(c, name="wr_kernel_from_table")
      import :: c_int, c_double, wr_error, c_ptr
      integer(c_int), value :: phases, lags
      real(c_double), value :: dt, step
      real(c_double), intent(in) :: table(*)
      type(wr_error), intent(out) :: err
      type(c_ptr) :: wr_kernel_from_table
    end function wr_kernel_from_table

    function wr_contact_create(kernel, cfg, err) bind(c, name="wr_contact_create")
      import :: c_ptr, wr_contact_config, wr_error
      type(c_ptr), value :: kernel
      type(wr_contact_config), intent(in) :: cfg
      type(wr_error), intent(out) :: err
      type(c_ptr) :: wr_contact_create
    end function wr_contact_create

    subroutine wr_contact_destroy(c) bind(c, name="wr_contact_destroy")
      import :: c_ptr
      type(c_ptr), value :: c
    end subroutine wr_contact_destroy

    function wr_contact_errmsg(c) bind(c, name="wr_contact_errmsg")
      import :: c_ptr
      type(c_ptr), value :: c
      type(c_ptr) :: wr_contact_errmsg
    end function wr_contact_errmsg

    ! out(3) = (Q N, w m, z m); pass an array (out may not be NULL here)
    function wr_contact_step(c, r, out) bind(c, name="wr_contact_step")
      import :: c_ptr, c_double, c_int
      type(c_ptr), value :: c
      real(c_double), value :: r
      real(c_double), intent(out) :: out(3)
      integer(c_int) :: wr_contact_step
    end function wr_contact_step

    ! every array may be NULL: c_null_ptr or c_loc(array)
    function wr_contact_run(c, n, r, force, rail, wheel) bind(c, name="wr_contact_run")
      import :: c_ptr, c_size_t, c_int
      type(c_ptr), value :: c
      integer(c_size_t), value :: n
      type(c_ptr), value :: r, force, rail, wheel
      integer(c_int) :: wr_contact_run
    end function wr_contact_run

    function wr_contact_steps(c) bind(c, name="wr_contact_steps")
      import :: c_ptr, c_size_t
      type(c_ptr), value :: c
      integer(c_size_t) :: wr_contact_steps
    end function wr_contact_steps

    function wr_contact_lost_steps(c) bind(c, name="wr_contact_lost_steps")
      import :: c_ptr, c_size_t
      type(c_ptr), value :: c
      integer(c_size_t) :: wr_contact_lost_steps
    end function wr_contact_lost_steps

    function wr_contact_flags(c) bind(c, name="wr_contact_flags")
      import :: c_ptr, c_int
      type(c_ptr), value :: c
      integer(c_int) :: wr_contact_flags
    end function wr_contact_flags

    function wr_contact_passivity(c, out) bind(c, name="wr_contact_passivity")
      import :: c_ptr, c_int, wr_passivity
      type(c_ptr), value :: c
      type(wr_passivity), intent(out) :: out
      integer(c_int) :: wr_contact_passivity
    end function wr_contact_passivity
    ! ---- excitation sources (wr_source.h); a wr_source * is type(c_ptr)
    function wr_source_flat_create(length, radius, shape, rounded_length, position, err) &
        bind(c, name="wr_source_flat_create")
      import :: c_double, c_int, wr_error, c_ptr
      real(c_double), value :: length, radius
      integer(c_int), value :: shape
      real(c_double), value :: rounded_length, position
      type(wr_error), intent(out) :: err
      type(c_ptr) :: wr_source_flat_create
    end function wr_source_flat_create

    function wr_source_joint_create(angle, length, position, radius, err) &
        bind(c, name="wr_source_joint_create")
      import :: c_double, wr_error, c_ptr
      real(c_double), value :: angle, length, position, radius
      type(wr_error), intent(out) :: err
      type(c_ptr) :: wr_source_joint_create
    end function wr_source_joint_create

    function wr_source_step_create(height, position, radius, err) bind(c, name="wr_source_step_create")
      import :: c_double, wr_error, c_ptr
      real(c_double), value :: height, position, radius
      type(wr_error), intent(out) :: err
      type(c_ptr) :: wr_source_step_create
    end function wr_source_step_create

    function wr_source_dip_create(depth, length, position, radius, err) &
        bind(c, name="wr_source_dip_create")
      import :: c_double, wr_error, c_ptr
      real(c_double), value :: depth, length, position, radius
      type(wr_error), intent(out) :: err
      type(c_ptr) :: wr_source_dip_create
    end function wr_source_dip_create

    function wr_source_measured_create(n, x, z, method, side, position, radius, err) &
        bind(c, name="wr_source_measured_create")
      import :: c_size_t, c_double, c_int, wr_error, c_ptr
      integer(c_size_t), value :: n
      real(c_double), intent(in) :: x(*), z(*)
      integer(c_int), value :: method, side
      real(c_double), value :: position, radius
      type(wr_error), intent(out) :: err
      type(c_ptr) :: wr_source_measured_create
    end function wr_source_measured_create

    subroutine wr_source_destroy(s) bind(c, name="wr_source_destroy")
      import :: c_ptr
      type(c_ptr), value :: s
    end subroutine wr_source_destroy

    function wr_source_kind_of(s) bind(c, name="wr_source_kind_of")
      import :: c_ptr, c_int
      type(c_ptr), value :: s
      integer(c_int) :: wr_source_kind_of
    end function wr_source_kind_of

    ! add /= 0: out(k) += z (sources add)
    function wr_source_sample(s, x0, n, step, add, out, err) bind(c, name="wr_source_sample")
      import :: c_ptr, c_double, c_size_t, c_int, wr_error
      type(c_ptr), value :: s
      real(c_double), value :: x0
      integer(c_size_t), value :: n
      real(c_double), value :: step
      integer(c_int), value :: add
      real(c_double), intent(inout) :: out(*)
      type(wr_error), intent(out) :: err
      integer(c_int) :: wr_source_sample
    end function wr_source_sample

    function wr_source_depth(s) bind(c, name="wr_source_depth")
      import :: c_ptr, c_double
      type(c_ptr), value :: s
      real(c_double) :: wr_source_depth
    end function wr_source_depth

    function wr_source_period(s) bind(c, name="wr_source_period")
      import :: c_ptr, c_double
      type(c_ptr), value :: s
      real(c_double) :: wr_source_period
    end function wr_source_period

    ! start and end may be NULL: c_null_ptr or c_loc(x)
    function wr_source_extent(s, start, end) bind(c, name="wr_source_extent")
      import :: c_ptr, c_int
      type(c_ptr), value :: s
      type(c_ptr), value :: start, end
      integer(c_int) :: wr_source_extent
    end function wr_source_extent

    function wr_source_flat_profile(s, n, u, out, err) bind(c, name="wr_source_flat_profile")
      import :: c_ptr, c_size_t, c_double, c_int, wr_error
      type(c_ptr), value :: s
      integer(c_size_t), value :: n
      real(c_double), intent(in) :: u(*)
      real(c_double), intent(out) :: out(*)
      type(wr_error), intent(out) :: err
      integer(c_int) :: wr_source_flat_profile
    end function wr_source_flat_profile

    ! the table of source kinds (names and texts as type(c_ptr) to C strings)
    function wr_source_kind_count() bind(c, name="wr_source_kind_count")
      import :: c_int
      integer(c_int) :: wr_source_kind_count
    end function wr_source_kind_count

    function wr_source_kind_name(kind) bind(c, name="wr_source_kind_name")
      import :: c_int, c_ptr
      integer(c_int), value :: kind
      type(c_ptr) :: wr_source_kind_name
    end function wr_source_kind_name

    function wr_source_kind_summary(kind) bind(c, name="wr_source_kind_summary")
      import :: c_int, c_ptr
      integer(c_int), value :: kind
      type(c_ptr) :: wr_source_kind_summary
    end function wr_source_kind_summary

    function wr_source_kind_lookup(name) bind(c, name="wr_source_kind_lookup")
      import :: c_char, c_int
      character(kind=c_char), intent(in) :: name(*)
      integer(c_int) :: wr_source_kind_lookup
    end function wr_source_kind_lookup

    function wr_source_kind_borne(kind) bind(c, name="wr_source_kind_borne")
      import :: c_int
      integer(c_int), value :: kind
      integer(c_int) :: wr_source_kind_borne
    end function wr_source_kind_borne

    function wr_source_kind_rolled(kind) bind(c, name="wr_source_kind_rolled")
      import :: c_int
      integer(c_int), value :: kind
      integer(c_int) :: wr_source_kind_rolled
    end function wr_source_kind_rolled

    function wr_source_kind_needs_points(kind) bind(c, name="wr_source_kind_needs_points")
      import :: c_int
      integer(c_int), value :: kind
      integer(c_int) :: wr_source_kind_needs_points
    end function wr_source_kind_needs_points

    function wr_source_param_count(kind) bind(c, name="wr_source_param_count")
      import :: c_int
      integer(c_int), value :: kind
      integer(c_int) :: wr_source_param_count
    end function wr_source_param_count

    function wr_source_param_name(kind, i) bind(c, name="wr_source_param_name")
      import :: c_int, c_ptr
      integer(c_int), value :: kind, i
      type(c_ptr) :: wr_source_param_name
    end function wr_source_param_name

    function wr_source_param_unit(kind, i) bind(c, name="wr_source_param_unit")
      import :: c_int, c_ptr
      integer(c_int), value :: kind, i
      type(c_ptr) :: wr_source_param_unit
    end function wr_source_param_unit

    function wr_source_param_reason(kind, i) bind(c, name="wr_source_param_reason")
      import :: c_int, c_ptr
      integer(c_int), value :: kind, i
      type(c_ptr) :: wr_source_param_reason
    end function wr_source_param_reason

    function wr_source_param_role(kind, i) bind(c, name="wr_source_param_role")
      import :: c_int
      integer(c_int), value :: kind, i
      integer(c_int) :: wr_source_param_role
    end function wr_source_param_role

    function wr_source_param_default(kind, i) bind(c, name="wr_source_param_default")
      import :: c_int, c_double
      integer(c_int), value :: kind, i
      real(c_double) :: wr_source_param_default
    end function wr_source_param_default

    function wr_source_param_range(kind, i, lo, hi, lo_open, hi_open) &
        bind(c, name="wr_source_param_range")
      import :: c_int, c_double
      integer(c_int), value :: kind, i
      real(c_double), intent(out) :: lo, hi
      integer(c_int), intent(out) :: lo_open, hi_open
      integer(c_int) :: wr_source_param_range
    end function wr_source_param_range

    function wr_source_param_index(kind, name) bind(c, name="wr_source_param_index")
      import :: c_int, c_char
      integer(c_int), value :: kind
      character(kind=c_char), intent(in) :: name(*)
      integer(c_int) :: wr_source_param_index
    end function wr_source_param_index

    ! params: wr_source_param_count(kind) values in table order
    function wr_source_create(kind, params, err) bind(c, name="wr_source_create")
      import :: c_int, c_double, c_ptr, wr_error
      integer(c_int), value :: kind
      real(c_double), intent(in) :: params(*)
      type(wr_error), intent(out) :: err
      type(c_ptr) :: wr_source_create
    end function wr_source_create

    function wr_source_params(s, params) bind(c, name="wr_source_params")
      import :: c_ptr, c_double, c_int
      type(c_ptr), value :: s
      real(c_double), intent(out) :: params(*)
      integer(c_int) :: wr_source_params
    end function wr_source_params

    ! wr_train.h: several wheels on one rail; indices i, j count from 0 (C)
    subroutine wr_kernel_set_config_init(cfg) bind(c, name="wr_kernel_set_config_init")
      import :: wr_kernel_set_config
      type(wr_kernel_set_config), intent(out) :: cfg
    end subroutine wr_kernel_set_config_init

    ! set_cfg may be c_null_ptr (defaults)
    function wr_kernel_set_create(track, kernel_cfg, wheels, offsets, set_cfg, err) &
        bind(c, name="wr_kernel_set_create")
      import :: c_ptr, wr_kernel_config, c_int, c_double, wr_error
      type(c_ptr), value :: track
      type(wr_kernel_config), intent(in) :: kernel_cfg
      integer(c_int), value :: wheels
      real(c_double), intent(in) :: offsets(*)
      type(c_ptr), value :: set_cfg
      type(wr_error), intent(out) :: err
      type(c_ptr) :: wr_kernel_set_create
    end function wr_kernel_set_create

    ! tables: c_loc of a target array of wheels**2 type(c_ptr), each c_loc of
    ! that pair's [P][lags] table or c_null_ptr
    function wr_kernel_set_from_tables(wheels, offsets, phases, dt, step, lag_first, lags, &
                                       tables, err) bind(c, name="wr_kernel_set_from_tables")
      import :: c_int, c_double, c_ptr, wr_error
      integer(c_int), value :: wheels
      real(c_double), intent(in) :: offsets(*)
      integer(c_int), value :: phases
      real(c_double), value :: dt, step
      integer(c_int), intent(in) :: lag_first(*), lags(*)
      type(c_ptr), value :: tables
      type(wr_error), intent(out) :: err
      type(c_ptr) :: wr_kernel_set_from_tables
    end function wr_kernel_set_from_tables

    subroutine wr_kernel_set_destroy(set) bind(c, name="wr_kernel_set_destroy")
      import :: c_ptr
      type(c_ptr), value :: set
    end subroutine wr_kernel_set_destroy

    function wr_kernel_set_wheels(set) bind(c, name="wr_kernel_set_wheels")
      import :: c_ptr, c_int
      type(c_ptr), value :: set
      integer(c_int) :: wr_kernel_set_wheels
    end function wr_kernel_set_wheels

    subroutine wr_kernel_set_size(set, phases, lags, dt, step) bind(c, name="wr_kernel_set_size")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: set
      integer(c_int), intent(out) :: phases, lags
      real(c_double), intent(out) :: dt, step
    end subroutine wr_kernel_set_size

    function wr_kernel_set_offset(set, i) bind(c, name="wr_kernel_set_offset")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: set
      integer(c_int), value :: i
      real(c_double) :: wr_kernel_set_offset
    end function wr_kernel_set_offset

    ! the table as type(c_ptr): c_f_pointer(p, t, [lags, phases])
    function wr_kernel_set_table(set, i, j, lag_first, lags) bind(c, name="wr_kernel_set_table")
      import :: c_ptr, c_int
      type(c_ptr), value :: set
      integer(c_int), value :: i, j
      integer(c_int), intent(out) :: lag_first, lags
      type(c_ptr) :: wr_kernel_set_table
    end function wr_kernel_set_table

    function wr_kernel_set_cross_precision(set) bind(c, name="wr_kernel_set_cross_precision")
      import :: c_ptr, c_int
      type(c_ptr), value :: set
      integer(c_int) :: wr_kernel_set_cross_precision
    end function wr_kernel_set_cross_precision

    function wr_kernel_set_bytes(set) bind(c, name="wr_kernel_set_bytes")
      import :: c_ptr, c_size_t
      type(c_ptr), value :: set
      integer(c_size_t) :: wr_kernel_set_bytes
    end function wr_kernel_set_bytes

    function wr_kernel_set_kernel(set) bind(c, name="wr_kernel_set_kernel")
      import :: c_ptr
      type(c_ptr), value :: set
      type(c_ptr) :: wr_kernel_set_kernel
    end function wr_kernel_set_kernel

    function wr_train_dt_limit(set, vehicle, cfg, dt_max, err) bind(c, name="wr_train_dt_limit")
      import :: c_ptr, wr_vehicle_config, wr_train_config, c_double, wr_error, c_int
      type(c_ptr), value :: set
      type(wr_vehicle_config), intent(in) :: vehicle
      type(wr_train_config), intent(in) :: cfg
      real(c_double), intent(out) :: dt_max
      type(wr_error), intent(out) :: err
      integer(c_int) :: wr_train_dt_limit
    end function wr_train_dt_limit

    function wr_train_create(set, vehicle, cfg, err) bind(c, name="wr_train_create")
      import :: c_ptr, wr_vehicle_config, wr_train_config, wr_error
      type(c_ptr), value :: set
      type(wr_vehicle_config), intent(in) :: vehicle
      type(wr_train_config), intent(in) :: cfg
      type(wr_error), intent(out) :: err
      type(c_ptr) :: wr_train_create
    end function wr_train_create

    function wr_vehicle_linear_model(v, dt, model, err) bind(c, name="wr_vehicle_linear_model")
      import :: wr_vehicle_config, c_double, wr_vehicle_model, wr_error, c_int
      type(wr_vehicle_config), intent(in) :: v
      real(c_double), value :: dt
      type(wr_vehicle_model), intent(out) :: model
      type(wr_error), intent(out) :: err
      integer(c_int) :: wr_vehicle_linear_model
    end function wr_vehicle_linear_model

    function wr_vehicle_bumpstop_model(v, stops, stop, dt, model, err) &
        bind(c, name="wr_vehicle_bumpstop_model")
      import :: wr_vehicle_config, c_int, wr_bump_stop, c_double, wr_vehicle_model, wr_error
      type(wr_vehicle_config), intent(in) :: v
      integer(c_int), value :: stops
      type(wr_bump_stop), intent(in) :: stop(*)
      real(c_double), value :: dt
      type(wr_vehicle_model), intent(out) :: model
      type(wr_error), intent(out) :: err
      integer(c_int) :: wr_vehicle_bumpstop_model
    end function wr_vehicle_bumpstop_model

    subroutine wr_vehicle_model_free(model) bind(c, name="wr_vehicle_model_free")
      import :: wr_vehicle_model
      type(wr_vehicle_model), intent(inout) :: model
    end subroutine wr_vehicle_model_free

    function wr_train_create_model(set, model, cfg, err) bind(c, name="wr_train_create_model")
      import :: c_ptr, wr_vehicle_model, wr_train_config, wr_error
      type(c_ptr), value :: set
      type(wr_vehicle_model), intent(inout) :: model
      type(wr_train_config), intent(in) :: cfg
      type(wr_error), intent(out) :: err
      type(c_ptr) :: wr_train_create_model
    end function wr_train_create_model

    subroutine wr_train_destroy(t) bind(c, name="wr_train_destroy")
      import :: c_ptr
      type(c_ptr), value :: t
    end subroutine wr_train_destroy

    function wr_train_errmsg(t) bind(c, name="wr_train_errmsg")
      import :: c_ptr
      type(c_ptr), value :: t
      type(c_ptr) :: wr_train_errmsg
    end function wr_train_errmsg

    function wr_train_wheels(t) bind(c, name="wr_train_wheels")
      import :: c_ptr, c_int
      type(c_ptr), value :: t
      integer(c_int) :: wr_train_wheels
    end function wr_train_wheels

    function wr_train_static_loads(t, loads) bind(c, name="wr_train_static_loads")
      import :: c_ptr, c_double, c_int
      type(c_ptr), value :: t
      real(c_double), intent(out) :: loads(*)
      integer(c_int) :: wr_train_static_loads
    end function wr_train_static_loads

    ! r(wheels) may be c_null_ptr (smooth); out(3, wheels) = (Q, w, z) per wheel
    function wr_train_step(t, r, out) bind(c, name="wr_train_step")
      import :: c_ptr, c_int
      type(c_ptr), value :: t
      type(c_ptr), value :: r, out
      integer(c_int) :: wr_train_step
    end function wr_train_step

    ! arrays (wheels, n) in Fortran order = [n][N] in C; each may be c_null_ptr
    function wr_train_run(t, n, r, force, rail, wheel) bind(c, name="wr_train_run")
      import :: c_ptr, c_size_t, c_int
      type(c_ptr), value :: t
      integer(c_size_t), value :: n
      type(c_ptr), value :: r, force, rail, wheel
      integer(c_int) :: wr_train_run
    end function wr_train_run

    function wr_train_steps(t) bind(c, name="wr_train_steps")
      import :: c_ptr, c_size_t
      type(c_ptr), value :: t
      integer(c_size_t) :: wr_train_steps
    end function wr_train_steps

    function wr_train_lost_steps(t, i) bind(c, name="wr_train_lost_steps")
      import :: c_ptr, c_int, c_size_t
      type(c_ptr), value :: t
      integer(c_int), value :: i
      integer(c_size_t) :: wr_train_lost_steps
    end function wr_train_lost_steps

    function wr_train_table_bytes(t) bind(c, name="wr_train_table_bytes")
      import :: c_ptr, c_size_t
      type(c_ptr), value :: t
      integer(c_size_t) :: wr_train_table_bytes
    end function wr_train_table_bytes

    ! A(2, wheels, wheels, count) complex as (re, im) pairs, C's [count][N][N][2]
    function wr_passivity_margin(wheels, count, A, margin, err) bind(c, name="wr_passivity_margin")
      import :: c_int, c_size_t, c_double, wr_error
      integer(c_int), value :: wheels
      integer(c_size_t), value :: count
      real(c_double), intent(in) :: A(*)
      real(c_double), intent(out) :: margin(*)
      type(wr_error), intent(out) :: err
      integer(c_int) :: wr_passivity_margin
    end function wr_passivity_margin

    function wr_kernel_set_passivity(set, out, err) bind(c, name="wr_kernel_set_passivity")
      import :: c_ptr, c_int, wr_passivity, wr_error
      type(c_ptr), value :: set
      type(wr_passivity), intent(out) :: out
      type(wr_error), intent(out) :: err
      integer(c_int) :: wr_kernel_set_passivity
    end function wr_kernel_set_passivity

    function wr_train_flags(t) bind(c, name="wr_train_flags")
      import :: c_ptr, c_int
      type(c_ptr), value :: t
      integer(c_int) :: wr_train_flags
    end function wr_train_flags

    function wr_train_passivity(t, out) bind(c, name="wr_train_passivity")
      import :: c_ptr, c_int, wr_passivity
      type(c_ptr), value :: t
      type(wr_passivity), intent(out) :: out
      integer(c_int) :: wr_train_passivity
    end function wr_train_passivity

    function wr_train_vehicle_state(t, x, v) bind(c, name="wr_train_vehicle_state")
      import :: c_ptr, c_int
      type(c_ptr), value :: t
      type(c_ptr), value :: x, v
      integer(c_int) :: wr_train_vehicle_state
    end function wr_train_vehicle_state
  end interface

  ! what the pointer helpers point at when there is nothing: zero-size
  ! sections of these (never written, so sharing them between threads is safe)
  type(wr_attachment), target, save, private :: no_attachments(1)
  real(c_double), target, save, private :: no_points(3, 1)

contains

  !> The attachments of cfg as a Fortran array a(1:cfg%n_attachments) that
  !> points into cfg's C array (no copy): a(i) is C's attachments[i - 1], and
  !> changing a(i) changes cfg (e.g. a(1)%param(1) = 60e6 for the soft pad of
  !> a wr_track_config_paper track).  Valid until a call that reallocates or
  !> releases the array (wr_track_config_add, wr_track_config_free, ...).
  !> A configuration without attachments gives a zero-size array.
  function wr_track_config_attachments(cfg) result(a)
    type(wr_track_config), intent(in) :: cfg
    type(wr_attachment), pointer :: a(:)
    if (cfg%n_attachments > 0 .and. c_associated(cfg%attachments)) then
      call c_f_pointer(cfg%attachments, a, [cfg%n_attachments])
    else
      a => no_attachments(1:0)
    end if
  end function wr_track_config_attachments

  !> a = a copy of attachment i of cfg, i = 1 .. cfg%n_attachments (C index
  !> i - 1).  A measured attachment's points still point into cfg.
  !> @return WR_OK, or WR_EINVAL (i out of range; a is then left alone).
  function wr_track_config_attachment(cfg, i, a) result(st)
    type(wr_track_config), intent(in) :: cfg
    integer, intent(in) :: i
    type(wr_attachment), intent(inout) :: a
    integer(c_int) :: st
    type(wr_attachment), pointer :: list(:)
    list => wr_track_config_attachments(cfg)
    st = WR_EINVAL
    if (i < 1 .or. i > size(list)) return
    a = list(i)
    st = WR_OK
  end function wr_track_config_attachment

  !> The table of a table kind (measured) as pts(3, a%n_points) pointing at
  !> a%points (no copy): row i of the C table is pts(:, i) = (freq Hz, k_real
  !> N/m, k_imag N/m).  Read only (it belongs to cfg or to the caller).
  !> An attachment without a table gives a zero-size array.
  function wr_attachment_points(a) result(pts)
    type(wr_attachment), intent(in) :: a
    real(c_double), pointer :: pts(:, :)
    if (a%n_points > 0 .and. c_associated(a%points)) then
      call c_f_pointer(a%points, pts, [3_c_size_t, a%n_points])
    else
      pts => no_points(:, 1:0)
    end if
  end function wr_attachment_points

  !> The Fortran string of a NUL-terminated C string (e.g. wr_strerror(st),
  !> wr_periodic_errmsg(p), wr_version()); "" for c_null_ptr.
  function wr_string(p) result(s)
    type(c_ptr), intent(in) :: p
    character(len=:), allocatable :: s
    character(kind=c_char), pointer :: chars(:)
    integer :: i, n
    interface
      function c_strlen(str) bind(c, name="strlen")
        import :: c_ptr, c_size_t
        type(c_ptr), value :: str
        integer(c_size_t) :: c_strlen
      end function c_strlen
    end interface
    if (.not. c_associated(p)) then
      s = ""
      return
    end if
    n = int(c_strlen(p))
    call c_f_pointer(p, chars, [n])
    allocate(character(len=n) :: s)
    do i = 1, n
      s(i:i) = chars(i)
    end do
  end function wr_string

  !> The message of a wr_error filled by a constructor.
  function wr_error_message(err) result(s)
    type(wr_error), intent(in) :: err
    character(len=:), allocatable :: s
    integer :: i, n
    n = 0
    do i = 1, WR_ERRMSG_SIZE
      if (err%message(i) == c_null_char) exit
      n = i
    end do
    allocate(character(len=n) :: s)
    do i = 1, n
      s(i:i) = err%message(i)
    end do
  end function wr_error_message

  !> s with a terminating c_null_char, for a const char * argument.
  function wr_cstring(s) result(c)
    character(len=*), intent(in) :: s
    character(kind=c_char, len=len_trim(s) + 1) :: c
    c = trim(s) // c_null_char
  end function wr_cstring
end module libwr
