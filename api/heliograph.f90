! The heliograph Fortran module: the C API of heliograph.h through iso_c_binding, with
! Fortran types, strings and arrays. Every function returns a status (HELIO_OK = 0) and
! never stops the program; the text of a failure comes from helio_config_text,
! helio_renderer_text or helio_source_text.
!
!   use heliograph
!   type(helio_config_t)   :: cfg
!   type(helio_renderer_t) :: r
!   type(helio_source_t)   :: src
!   ierr = helio_load_config(cfg, 'run.toml')
!   ierr = helio_renderer_create(r, cfg, MPI_COMM_WORLD, [helio_box([i0, j0, k0], [ni, nj, nk])])
!   ierr = helio_source_create(src, r)
!   ierr = helio_source_add(src, 1, 'N', density, ghost=[2, 2, 2])   ! density(-1:ni+2, ...)
!   if (helio_due(r, step, t)) ierr = helio_render(r, step, t, src)
!   ierr = helio_finish(r)
!   call helio_destroy(src); call helio_destroy(r); call helio_destroy(cfg)
!
! Arrays handed to helio_source_add are read at each helio_render: they must keep their
! place until then (allocatable or TARGET arrays, passed whole), and hold the block with
! `ghost` cells before its first active cell on each axis.
module heliograph
  use, intrinsic :: iso_c_binding
  implicit none
  private

  integer, parameter, public :: HELIO_OK = 0, HELIO_ERROR_CONFIG = 1, HELIO_ERROR_ARGUMENT = 2, &
                                HELIO_ERROR_STATE = 3, HELIO_ERROR_MEMORY = 4, HELIO_ERROR_INTERNAL = 5
  integer, parameter, public :: HELIO_INFO = 0, HELIO_WARNING = 1, HELIO_ERROR = 2
  ! helio_moment_t%quantity and the vector callback's field
  integer, parameter, public :: HELIO_N = 0, HELIO_NPPC = 1, HELIO_RHO = 2, HELIO_CHARGE = 3, &
                                HELIO_T = 4, HELIO_V = 5
  integer, parameter, public :: HELIO_E = 0, HELIO_B = 1, HELIO_J = 2

  integer(c_int), parameter :: FLOAT32 = 1, FLOAT64 = 2, ORDER_FORTRAN = 1

  type, public :: helio_config_t
    type(c_ptr) :: ptr = c_null_ptr
  end type
  type, public :: helio_renderer_t
    type(c_ptr) :: ptr = c_null_ptr
  end type
  type, public :: helio_source_t
    type(c_ptr) :: ptr = c_null_ptr
  end type

  ! A block of the global grid: lo its first cell, 0-based global indices; n its cells per
  ! axis (1 on the axes a 2D grid does not have).
  type, bind(c), public :: helio_box_t
    integer(c_int64_t) :: lo(3) = 0
    integer(c_int64_t) :: n(3) = 1
  end type

  type, bind(c), public :: helio_stats_t
    integer(c_int64_t) :: frames_rendered, frames_dropped, frames_rejected, messages_dropped, &
                          non_finite, device_bytes, render_calls
    real(c_double) :: blocked_ms_total, blocked_ms_median, source_ms_total, render_ms_median
  end type

  ! What a moment callback is asked for (see heliograph.h, helio_moment).
  type, bind(c), public :: helio_moment_t
    integer(c_int) :: quantity, index(2), n_species
    type(c_ptr) :: species, name
  end type
  ! Where a callback writes: helio_view_array gives it as an array of the block's cells.
  type, bind(c), public :: helio_view_t
    type(c_ptr) :: data
    integer(c_int64_t) :: lo(3), n(3), stride(3)
    integer(c_int) :: block
  end type

  type, bind(c) :: array_c
    type(c_ptr) :: data
    integer(c_int) :: type, order
    integer(c_int64_t) :: dims(3), ghost(3), stride(3)
  end type
  type, bind(c) :: options_c
    type(c_ptr) :: output_folder
    type(c_funptr) :: log
    type(c_ptr) :: log_user
    integer(c_int) :: queue_frames
  end type

  ! The callbacks' interfaces: write into helio_view_array(view), return 1 when done and 0
  ! when the field cannot be provided.
  abstract interface
    function helio_moment_callback(user, request, view) bind(c) result(ok)
      import :: c_ptr, c_int, helio_moment_t, helio_view_t
      type(c_ptr), value :: user
      type(helio_moment_t), intent(in) :: request
      type(helio_view_t), intent(in) :: view
      integer(c_int) :: ok
    end function
    function helio_vector_callback(user, field, component, view) bind(c) result(ok)
      import :: c_ptr, c_int, helio_view_t
      type(c_ptr), value :: user
      integer(c_int), value :: field, component
      type(helio_view_t), intent(in) :: view
      integer(c_int) :: ok
    end function
  end interface
  public :: helio_moment_callback, helio_vector_callback

  interface
    integer(c_int) function c_load_file(path, out) bind(c, name='helio_config_load_file')
      import :: c_char, c_int, c_ptr
      character(kind=c_char), intent(in) :: path(*)
      type(c_ptr), intent(out) :: out
    end function
    integer(c_int) function c_load_string(text, name, out) bind(c, name='helio_config_load_string')
      import :: c_char, c_int, c_ptr
      character(kind=c_char), intent(in) :: text(*), name(*)
      type(c_ptr), intent(out) :: out
    end function
    integer(c_int) function c_config_message(h, buffer, size, length) bind(c, name='helio_config_message')
      import :: c_ptr, c_int, c_char, c_size_t
      type(c_ptr), value :: h
      character(kind=c_char), intent(out) :: buffer(*)
      integer(c_size_t), value :: size
      integer(c_size_t), intent(out) :: length
    end function
    integer(c_int) function c_renderer_message(h, buffer, size, length) bind(c, name='helio_renderer_message')
      import :: c_ptr, c_int, c_char, c_size_t
      type(c_ptr), value :: h
      character(kind=c_char), intent(out) :: buffer(*)
      integer(c_size_t), value :: size
      integer(c_size_t), intent(out) :: length
    end function
    integer(c_int) function c_source_message(h, buffer, size, length) bind(c, name='helio_source_message')
      import :: c_ptr, c_int, c_char, c_size_t
      type(c_ptr), value :: h
      character(kind=c_char), intent(out) :: buffer(*)
      integer(c_size_t), value :: size
      integer(c_size_t), intent(out) :: length
    end function
    integer(c_int) function c_config_grid(h, dim, resolution, lo, hi) bind(c, name='helio_config_grid')
      import :: c_ptr, c_int, c_int64_t, c_double
      type(c_ptr), value :: h
      integer(c_int), intent(out) :: dim
      integer(c_int64_t), intent(out) :: resolution(3)
      real(c_double), intent(out) :: lo(3), hi(3)
    end function
    subroutine c_config_destroy(h) bind(c, name='helio_config_destroy')
      import :: c_ptr
      type(c_ptr), value :: h
    end subroutine
    subroutine c_options_init(o) bind(c, name='helio_renderer_options_init')
      import :: options_c
      type(options_c), intent(out) :: o
    end subroutine
    integer(c_int) function c_renderer_create_f(cfg, comm, boxes, n_boxes, options, out) &
        bind(c, name='helio_renderer_create_f')
      import :: c_ptr, c_int, helio_box_t, options_c
      type(c_ptr), value :: cfg
      integer(c_int), value :: comm  ! MPI_Fint
      type(helio_box_t), intent(in) :: boxes(*)
      integer(c_int), value :: n_boxes
      type(options_c), intent(in) :: options
      type(c_ptr), intent(out) :: out
    end function
    integer(c_int) function c_active(h, active) bind(c, name='helio_active')
      import :: c_ptr, c_int
      type(c_ptr), value :: h
      integer(c_int), intent(out) :: active
    end function
    integer(c_int) function c_due(h, step, time, due) bind(c, name='helio_due')
      import :: c_ptr, c_int, c_int64_t, c_double
      type(c_ptr), value :: h
      integer(c_int64_t), value :: step
      real(c_double), value :: time
      integer(c_int), intent(out) :: due
    end function
    integer(c_int) function c_render(h, step, time, src) bind(c, name='helio_render')
      import :: c_ptr, c_int, c_int64_t, c_double
      type(c_ptr), value :: h
      integer(c_int64_t), value :: step
      real(c_double), value :: time
      type(c_ptr), value :: src
    end function
    integer(c_int) function c_relayout(h, boxes, n_boxes) bind(c, name='helio_relayout')
      import :: c_ptr, c_int, helio_box_t
      type(c_ptr), value :: h
      type(helio_box_t), intent(in) :: boxes(*)
      integer(c_int), value :: n_boxes
    end function
    integer(c_int) function c_finish(h) bind(c, name='helio_finish')
      import :: c_ptr, c_int
      type(c_ptr), value :: h
    end function
    integer(c_int) function c_stats(h, s) bind(c, name='helio_stats_get')
      import :: c_ptr, c_int, helio_stats_t
      type(c_ptr), value :: h
      type(helio_stats_t), intent(out) :: s
    end function
    subroutine c_renderer_destroy(h) bind(c, name='helio_renderer_destroy')
      import :: c_ptr
      type(c_ptr), value :: h
    end subroutine
    integer(c_int) function c_source_create(r, out) bind(c, name='helio_source_create')
      import :: c_ptr, c_int
      type(c_ptr), value :: r
      type(c_ptr), intent(out) :: out
    end function
    integer(c_int) function c_source_add_array(h, block, field, array) bind(c, name='helio_source_add_array')
      import :: c_ptr, c_int, c_char, array_c
      type(c_ptr), value :: h
      integer(c_int), value :: block
      character(kind=c_char), intent(in) :: field(*)
      type(array_c), intent(in) :: array
    end function
    integer(c_int) function c_source_clear(h) bind(c, name='helio_source_clear')
      import :: c_ptr, c_int
      type(c_ptr), value :: h
    end function
    integer(c_int) function c_source_set_callbacks(h, moment, vector, user) bind(c, name='helio_source_set_callbacks')
      import :: c_ptr, c_int, c_funptr
      type(c_ptr), value :: h
      type(c_funptr), value :: moment, vector
      type(c_ptr), value :: user
    end function
    subroutine c_source_destroy(h) bind(c, name='helio_source_destroy')
      import :: c_ptr
      type(c_ptr), value :: h
    end subroutine
  end interface

  interface helio_source_add
    module procedure add_real32_2d, add_real64_2d, add_real32_3d, add_real64_3d
  end interface
  interface helio_destroy
    module procedure destroy_config, destroy_renderer, destroy_source
  end interface

  public :: helio_load_config, helio_load_config_string, helio_config_text, helio_config_grid
  public :: helio_box, helio_renderer_create, helio_renderer_text, helio_active, helio_due, helio_render
  public :: helio_relayout, helio_finish, helio_stats
  public :: helio_source_create, helio_source_add, helio_source_clear, helio_source_set_callbacks
  public :: helio_source_text, helio_view_array, helio_destroy

contains

  function c_string(s) result(c)
    character(*), intent(in) :: s
    character(kind=c_char, len=len(s) + 1) :: c
    c = s // c_null_char
  end function

  ! Fetches a handle's text through one of the *_message calls (length first, then the text).
  function text_of(which, h) result(text)
    integer, intent(in) :: which
    type(c_ptr), intent(in) :: h
    character(:), allocatable :: text
    character(kind=c_char) :: probe(1)
    character(kind=c_char), allocatable :: buffer(:)
    integer(c_size_t) :: length
    integer(c_int) :: rc
    integer :: i
    text = ''
    if (.not. c_associated(h)) return
    rc = call_message(which, h, probe, 0_c_size_t, length)
    if (rc /= HELIO_OK) return
    allocate(buffer(length + 1))
    rc = call_message(which, h, buffer, length + 1, length)
    text = repeat(' ', int(length))
    do i = 1, int(length)
      text(i:i) = buffer(i)
    end do
  end function

  integer(c_int) function call_message(which, h, buffer, size, length) result(rc)
    integer, intent(in) :: which
    type(c_ptr), intent(in) :: h
    character(kind=c_char), intent(out) :: buffer(*)
    integer(c_size_t), intent(in) :: size
    integer(c_size_t), intent(out) :: length
    select case (which)
    case (1)
      rc = c_config_message(h, buffer, size, length)
    case (2)
      rc = c_renderer_message(h, buffer, size, length)
    case default
      rc = c_source_message(h, buffer, size, length)
    end select
  end function

  ! ---- configuration -----------------------------------------------------------------------

  integer function helio_load_config(cfg, path) result(rc)
    type(helio_config_t), intent(out) :: cfg
    character(*), intent(in) :: path
    rc = c_load_file(c_string(path), cfg%ptr)
  end function

  integer function helio_load_config_string(cfg, text, name) result(rc)
    type(helio_config_t), intent(out) :: cfg
    character(*), intent(in) :: text
    character(*), intent(in), optional :: name
    if (present(name)) then
      rc = c_load_string(c_string(text), c_string(name), cfg%ptr)
    else
      rc = c_load_string(c_string(text), c_string('<string>'), cfg%ptr)
    end if
  end function

  ! Every diagnostic, one per line ("run.toml:12: error: render.width: ...").
  function helio_config_text(cfg) result(text)
    type(helio_config_t), intent(in) :: cfg
    character(:), allocatable :: text
    text = text_of(1, cfg%ptr)
  end function

  ! The configuration's grid: dimension, cells and physical extent per axis (1 and 0 on the
  ! axes it lacks).
  integer function helio_config_grid(cfg, dim, resolution, lo, hi) result(rc)
    type(helio_config_t), intent(in) :: cfg
    integer, intent(out) :: dim, resolution(3)
    real(c_double), intent(out) :: lo(3), hi(3)
    integer(c_int) :: d
    integer(c_int64_t) :: res(3)
    rc = c_config_grid(cfg%ptr, d, res, lo, hi)
    dim = int(d)
    resolution = int(res)
  end function

  ! ---- renderer ----------------------------------------------------------------------------

  ! lo: the block's first cell (0-based global indices); n: its cells per axis. Two entries
  ! for a 2D grid.
  type(helio_box_t) function helio_box(lo, n) result(b)
    integer, intent(in) :: lo(:), n(:)
    b%lo(1:size(lo)) = lo
    b%n(1:size(n)) = n
  end function

  ! Collective over comm (an MPI_Fint handle: MPI_COMM_WORLD from `use mpi`, comm%MPI_VAL
  ! from `use mpi_f08`).
  integer function helio_renderer_create(r, cfg, comm, boxes, output_folder, queue_frames) result(rc)
    type(helio_renderer_t), intent(out) :: r
    type(helio_config_t), intent(in) :: cfg
    integer, intent(in) :: comm
    type(helio_box_t), intent(in) :: boxes(:)
    character(*), intent(in), optional :: output_folder
    integer, intent(in), optional :: queue_frames
    type(options_c) :: opt
    character(kind=c_char, len=:), allocatable, target :: folder
    call c_options_init(opt)
    if (present(output_folder)) then
      folder = c_string(output_folder)
      opt%output_folder = c_loc(folder)
    end if
    if (present(queue_frames)) opt%queue_frames = int(queue_frames, c_int)
    rc = c_renderer_create_f(cfg%ptr, int(comm, c_int), boxes, int(size(boxes), c_int), opt, r%ptr)
  end function

  function helio_renderer_text(r) result(text)
    type(helio_renderer_t), intent(in) :: r
    character(:), allocatable :: text
    text = text_of(2, r%ptr)
  end function

  logical function helio_active(r)
    type(helio_renderer_t), intent(in) :: r
    integer(c_int) :: a
    helio_active = .false.
    if (c_active(r%ptr, a) == HELIO_OK) helio_active = a /= 0
  end function

  ! Whether step / time is a render step (the same on every rank).
  logical function helio_due(r, step, time)
    type(helio_renderer_t), intent(in) :: r
    integer, intent(in) :: step
    real(c_double), intent(in) :: time
    integer(c_int) :: d
    helio_due = .false.
    if (c_due(r%ptr, int(step, c_int64_t), time, d) == HELIO_OK) helio_due = d /= 0
  end function

  ! Collective. HELIO_ERROR_ARGUMENT when the source could not provide a field (the scene
  ! was skipped; helio_source_text says why).
  integer function helio_render(r, step, time, src) result(rc)
    type(helio_renderer_t), intent(in) :: r
    integer, intent(in) :: step
    real(c_double), intent(in) :: time
    type(helio_source_t), intent(in) :: src
    rc = c_render(r%ptr, int(step, c_int64_t), time, src%ptr)
  end function

  ! Collective: this rank's blocks after the code rebalanced. Arrays handed over for the old
  ! blocks are not read again: add them anew.
  integer function helio_relayout(r, boxes) result(rc)
    type(helio_renderer_t), intent(in) :: r
    type(helio_box_t), intent(in) :: boxes(:)
    rc = c_relayout(r%ptr, boxes, int(size(boxes), c_int))
  end function

  integer function helio_finish(r) result(rc)
    type(helio_renderer_t), intent(in) :: r
    rc = c_finish(r%ptr)
  end function

  integer function helio_stats(r, s) result(rc)
    type(helio_renderer_t), intent(in) :: r
    type(helio_stats_t), intent(out) :: s
    rc = c_stats(r%ptr, s)
  end function

  ! ---- field source ------------------------------------------------------------------------

  integer function helio_source_create(src, r) result(rc)
    type(helio_source_t), intent(out) :: src
    type(helio_renderer_t), intent(in) :: r
    rc = c_source_create(r%ptr, src%ptr)
  end function

  integer function add_array(src, block, field, data, f64, dims, ghost) result(rc)
    type(helio_source_t), intent(in) :: src
    integer, intent(in) :: block
    character(*), intent(in) :: field
    type(c_ptr), intent(in) :: data
    logical, intent(in) :: f64
    integer, intent(in) :: dims(:)
    integer, intent(in), optional :: ghost(:)
    type(array_c) :: a
    a%data = data
    a%type = merge(FLOAT64, FLOAT32, f64)
    a%order = ORDER_FORTRAN
    a%dims = 1
    a%dims(1:size(dims)) = dims
    a%ghost = 0
    if (present(ghost)) a%ghost(1:size(ghost)) = ghost
    a%stride = 0
    rc = c_source_add_array(src%ptr, int(block - 1, c_int), c_string(field), a)
  end function

  ! field: a moment ('N', 'N_2', 'Rho_1', 'Txy', 'V1_2') or a vector component ('E1', 'Bx',
  ! 'J3'); block: the position of the block in the boxes given to helio_renderer_create
  ! (1-based); ghost: cells before the block's first active cell on each axis (default 0).
  integer function add_real32_2d(src, block, field, a, ghost) result(rc)
    type(helio_source_t), intent(in) :: src
    integer, intent(in) :: block
    character(*), intent(in) :: field
    real(c_float), intent(in), target, contiguous :: a(:, :)
    integer, intent(in), optional :: ghost(:)
    rc = add_array(src, block, field, c_loc(a), .false., shape(a), ghost)
  end function
  integer function add_real64_2d(src, block, field, a, ghost) result(rc)
    type(helio_source_t), intent(in) :: src
    integer, intent(in) :: block
    character(*), intent(in) :: field
    real(c_double), intent(in), target, contiguous :: a(:, :)
    integer, intent(in), optional :: ghost(:)
    rc = add_array(src, block, field, c_loc(a), .true., shape(a), ghost)
  end function
  integer function add_real32_3d(src, block, field, a, ghost) result(rc)
    type(helio_source_t), intent(in) :: src
    integer, intent(in) :: block
    character(*), intent(in) :: field
    real(c_float), intent(in), target, contiguous :: a(:, :, :)
    integer, intent(in), optional :: ghost(:)
    rc = add_array(src, block, field, c_loc(a), .false., shape(a), ghost)
  end function
  integer function add_real64_3d(src, block, field, a, ghost) result(rc)
    type(helio_source_t), intent(in) :: src
    integer, intent(in) :: block
    character(*), intent(in) :: field
    real(c_double), intent(in), target, contiguous :: a(:, :, :)
    integer, intent(in), optional :: ghost(:)
    rc = add_array(src, block, field, c_loc(a), .true., shape(a), ghost)
  end function

  integer function helio_source_clear(src) result(rc)
    type(helio_source_t), intent(in) :: src
    rc = c_source_clear(src%ptr)
  end function

  ! moment / vector: c_funloc of a helio_moment_callback / helio_vector_callback, or
  ! c_null_funptr; user: passed to them unchanged.
  integer function helio_source_set_callbacks(src, moment, vector, user) result(rc)
    type(helio_source_t), intent(in) :: src
    ! By value: a c_funloc(...) argument then travels in a register, not as a constant
    ! the linker would have to relocate in read-only data.
    type(c_funptr), value :: moment, vector
    type(c_ptr), intent(in), optional :: user
    if (present(user)) then
      rc = c_source_set_callbacks(src%ptr, moment, vector, user)
    else
      rc = c_source_set_callbacks(src%ptr, moment, vector, c_null_ptr)
    end if
  end function

  function helio_source_text(src) result(text)
    type(helio_source_t), intent(in) :: src
    character(:), allocatable :: text
    text = text_of(3, src%ptr)
  end function

  ! The block's active cells as p(1:n1, 1:n2, 1:n3): the view is a section of an x1-fastest
  ! array (heliograph.h), so this is a pointer into heliograph's buffer, not a copy.
  function helio_view_array(view) result(p)
    type(helio_view_t), intent(in) :: view
    real(c_float), pointer :: p(:, :, :)
    real(c_float), pointer :: whole(:, :, :)
    call c_f_pointer(view%data, whole, [view%stride(2), view%stride(3) / view%stride(2), view%n(3)])
    p => whole(1:view%n(1), 1:view%n(2), 1:view%n(3))
  end function

  subroutine destroy_config(cfg)
    type(helio_config_t), intent(inout) :: cfg
    call c_config_destroy(cfg%ptr)
    cfg%ptr = c_null_ptr
  end subroutine
  ! Finishes first when helio_finish was not called (collective then).
  subroutine destroy_renderer(r)
    type(helio_renderer_t), intent(inout) :: r
    call c_renderer_destroy(r%ptr)
    r%ptr = c_null_ptr
  end subroutine
  subroutine destroy_source(src)
    type(helio_source_t), intent(inout) :: src
    call c_source_destroy(src%ptr)
    src%ptr = c_null_ptr
  end subroutine

end module heliograph
