# linsd configuration: RoboSense RS-LiDAR-16 + Xsens MTi.
# Every value equals the built-in default except the lidar.* values marked "RS-16" (tests/core
# checks it). Units are SI unless stated. Override any key on the command
# line with --set key=value (value parsed as YAML), e.g. --set lidar.cut_azimuth_deg=180.
# Key reference: docs/config.md. Unknown keys, wrong types and out-of-range values are errors.

lidar:
  model: rs16                   # RS-16; vlp16 | vlp16_hires | rs16 (RS-16 has no product byte)
  bind_address: "0.0.0.0"       # local IPv4 address the UDP sockets bind to
  port: 6699                    # RS-16; UDP port of the MSOP data packets (1248 bytes)
  aux_port: 7788                # RS-16; UDP port of the DIFOP device-info packets (1248 bytes)
  sensor_address: "192.168.1.200"  # RS-16 factory address; only this IPv4 source is accepted ("" = any)
  min_range: 0.4                # m; returns closer than this are dropped
  max_range: 150                # RS-16; m, returns farther than this are dropped
  cut_azimuth_deg: 0            # deg in [0, 360); a revolution ends where the azimuth crosses this
  max_columns: 4000             # firings per revolution a scan buffer holds (300 rpm: 3617)
  scan_pool_size: 8             # scan buffers allocated at start-up (count)
  receive_buffer_bytes: 4194304 # bytes; SO_RCVBUF requested for the lidar socket
  vertical_angles_deg: []       # deg; RS-16 only: fallback elevations in channel order ([] = nominal)
  rs16_distance_resolution: 0.005  # m per LSB; RS-16 only (0.005 new firmware, 0.01 old)
  max_returns: 2                # returns per firing the scan buffers are sized for (1 or 2)
  max_scan_duration_s: 0.3      # s; a scan is cut after this even without crossing the cut azimuth
  max_clock_offset_s: 0.25      # s; |sensor - receive clock| above this = not GPS locked (docs/time.md)
  max_packet_rate_factor: 1.5   # x the model's physical packet rate; faster packets are rejected (docs/reliability.md)
  integrity_hold_s: 1.0         # s; scans stay flagged (pose status degraded) this long after a rejected packet

imu:
  device: "/dev/ttyUSB0"        # serial device of the MTi
  baud: 115200                  # bit/s
  rate_hz: 400                  # Hz; inertial output rate configured on the device
  configure_device: true        # send GoToConfig / SetOutputConfiguration / GoToMeasurement at start
  clock_segment_s: 1            # s; SampleTimeFine offset estimator keeps one minimum per segment
  clock_segments: 16            # count; segment minima in the offset/drift fit (16 s history)
  clock_jump_s: 0.5             # s; an offset change beyond this is a device reset / clock step
  max_acceleration: 156.9064    # m/s^2; a sample with a larger (or non-finite) component is dropped (MTi: 16 g)
  max_angular_rate: 34.906585039886591  # rad/s; a larger (or non-finite) rate is dropped (MTi: 2000 deg/s)
  noise:
    accel_density: 0.0014       # m/s^2/sqrt(Hz); accelerometer white noise
    gyro_density: 0.00017       # rad/s/sqrt(Hz); gyroscope white noise
    accel_bias_walk: 0.0001     # m/s^3/sqrt(Hz); accelerometer bias random walk
    gyro_bias_walk: 0.00001     # rad/s^2/sqrt(Hz); gyroscope bias random walk

extrinsic:
  lidar_in_imu:                 # pose of the lidar frame in the IMU frame
    translation: [0, 0, 0]      # m; [x, y, z] of the lidar origin in the IMU frame
    quaternion: [0, 0, 0, 1]    # [x, y, z, w]; rotation lidar -> IMU, unit norm (+-1e-3, normalised)

output:
  destination: "127.0.0.1:9870" # host:port the pose datagrams are sent to (UDP); one-stream shorthand
  format: linsd                 # linsd | mavlink (ODOMETRY); one-stream shorthand
  streams: []                   # [] = the one stream above; a list replaces it (destination/format are then not used), e.g.
  #   - {destination: "127.0.0.1:9870", format: linsd}                   # rate_hz 0: every IMU sample
  #   - {serial: /dev/ttyAMA0, baud: 921600, format: mavlink, rate_hz: 50} # to an autopilot (docs/integration.md)

mavlink:
  system_id: 1                  # the vehicle's MAVLink system id (ArduPilot SYSID_THISMAV, PX4 MAV_SYS_ID)
  component_id: 197             # MAV_COMP_ID_VISUAL_INERTIAL_ODOMETRY

mapping:
  enabled: true                 # run the map-refined odometry (MRO) stage
  loop_closure: false           # close loops when a visited place is seen again
  local_radius: 80              # m; local map kept around the vehicle (memory is bounded)
  keyframe_distance: 1          # m travelled between map keyframes
  keyframe_angle_deg: 8.6       # deg turned between map keyframes
  map_path: "map.pcd"           # map written by linsd run on SIGUSR1 and at shutdown

estimator:                      # LIO: feature extraction + robocentric iterated ESKF (docs/estimator.md)
  features:
    columns: 0                  # count; range-image width (0 = from the lidar geometry)
    min_range: 0.5              # m; closer points are not used for features
    max_range: 120              # m; farther points are not used for features
    ground_max_elevation_deg: 0 # deg; rings below this elevation are ground candidates
    ground_max_slope_deg: 10    # deg; steepest ground slope between adjacent rings
    sensor_mount_angle_deg: 0   # deg; lidar pitch on the vehicle (ground test)
    ground_column_stride: 5     # count; keep every n-th ground column as a planar candidate
    segment_theta_deg: 60       # deg; LeGO-LOAM segmentation angle criterion
    segment_min_points: 30      # count; a cluster this large is always kept
    segment_valid_points: 5     # count; a smaller cluster is kept if it has this many points ...
    segment_valid_rings: 3      # count; ... on at least this many rings
    sectors: 6                  # count; sectors per ring for the feature quotas
    max_sharp: 2                # count per sector; sharp (edge) features
    max_less_sharp: 20          # count per sector; less-sharp features (includes the sharp ones)
    max_flat: 4                 # count per sector; flat (planar) features
    edge_threshold: 0.1         # curvature (dimensionless) above which a point is an edge
    surf_threshold: 0.1         # curvature (dimensionless) below which a point is planar
    occlusion_gap: 0.3          # m; range jump between neighbours marking an occlusion
    parallel_ratio: 0.02        # ratio; relative range step marking a beam-parallel surface
    less_flat_voxel: 0.2        # m; voxel of the less-flat downsampling
  filter:
    max_iterations: 5           # count; iterations of the iterated update (paper Eq. (12)-(17))
    converge_translation: 0.001 # m; iteration step below which the update has converged
    converge_rotation: 0.0001   # rad; iteration step below which the update has converged
    lidar_noise_std: 0.05       # m; std of a point-to-edge/plane distance (M_k)
    huber_delta: 0.1            # m; residual beyond which the Huber weight falls off
    max_residual: 1             # m; correspondences with a larger distance are dropped
    neighbor_voxel: 1           # m; cell of the voxel hash over the previous scan (>= max_neighbor_distance)
    max_neighbor_distance: 1    # m; farthest neighbour of a correspondence
    plane_tolerance: 0.05       # m; neighbours must lie this close to their plane
    edge_tolerance: 0.05        # m; neighbours must lie this close to their line
    research_distance: 0.05     # m; a feature moved more than this between iterations is matched again (0 = always)
    min_correspondences: 30     # count; fewer matches: the scan is not used (IMU only)
    degeneracy_min_eigen: 400   # 1/m^2; lidar information eigenvalue below which a direction is degenerate
    lidar_update: true          # apply the lidar update (false: IMU only, for tests)
    init_velocity_std: 0.05     # m/s; initial velocity std (stationary start)
    init_velocity_std_moving: 2 # m/s; initial velocity std (moving start, and after a reset)
    init_accel_bias_std: 0.05   # m/s^2; initial accelerometer bias std
    init_gyro_bias_std: 0.002   # rad/s; initial gyroscope bias std (stationary start)
    init_gyro_bias_std_moving: 0.01  # rad/s; initial gyroscope bias std (moving start)
    init_gravity_std: 0.05      # m/s^2; initial gravity std (stationary start)
    init_gravity_std_moving: 0.2  # m/s^2; initial gravity std (moving start)
    max_speed: 40               # m/s; faster = divergence (reset)
    max_step_translation: 5     # m; larger motion between two scans = divergence (reset)
    max_rms_residual: 0.5       # m; larger weighted RMS residual after the update = divergence (reset)
    max_covariance: 10000       # SI units of each state; a larger error-state variance = divergence (reset)
    consistency_window: 20      # scans; window of the lidar/IMU consistency test (NIS)
    max_mean_nis: 5             # NIS per degree of freedom (1 = consistent); above: lidar and IMU disagree, poses degraded
    inconsistent_reset_scans: 20  # inconsistent scans with no consistent one between = divergence: reset to the last consistent biases (0 = never)
  init:
    window_s: 1                 # s; IMU averaging window of the start-up
    gravity: 9.81               # m/s^2; local gravity magnitude
    stationary_gyro_std: 0.01   # rad/s; gyro std below which the start is stationary
    stationary_accel_std: 0.05  # m/s^2; accelerometer std below which the start is stationary
    accel_bias: [0, 0, 0]       # m/s^2; [x, y, z] accelerometer bias from an off-line calibration
  covariance:                   # the published pose covariance only (docs/accuracy.md, "Honest covariance"); no estimate changes
    point_correlation: 4        # count; lidar points per independent one (N / N_eff): each scan's lidar information is divided by it
    residual_scaling: true      # also divide it by the residuals' reduced chi-square when above 1
    nis_scaling: true           # also divide it by the consistency window's mean NIS per degree of freedom when above 1
    position_per_metre: 0.01    # m^2 per m travelled; position variance (each axis) of unmodelled errors per scan
    attitude_per_metre: 0.000003  # rad^2 per m travelled; attitude variance (each axis) of unmodelled errors per scan
    attitude_per_radian: 0.0001 # rad^2 per rad turned; attitude variance (each axis) of unmodelled errors per scan
  max_scan_points: 80000        # count; points per scan the estimator buffers hold
  imu_buffer: 4096              # count; IMU samples kept between two scans
  max_imu_gap_s: 0.05           # s; longer IMU intervals are counted as gaps

realtime:                       # each setting degrades to a logged warning when not permitted
  mlockall: false               # lock all memory at start-up (RLIMIT_MEMLOCK / CAP_IPC_LOCK)
  lidar_rx:                     # lidar receive thread
    cpu: -1                     # CPU to pin the thread to; -1 = not pinned
    priority: 0                 # SCHED_FIFO 1..99 (CAP_SYS_NICE, granted by the unit); 0 = normal
  imu_rx:                       # IMU receive thread
    cpu: -1
    priority: 0
  estimator:                    # odometry thread (features + iterated ESKF)
    cpu: -1
    priority: 0
  mapping:                      # map refinement: keep it below the estimator and output
    cpu: -1
    priority: 0
  output:                       # IMU-rate pose output (latency-critical)
    cpu: -1
    priority: 0

daemon:
  memory_budget_mb: 1024        # MiB; what the configuration allocates at start-up (scan pool, estimator and mapping buffers) must fit
