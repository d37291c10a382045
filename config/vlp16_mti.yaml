# linsd configuration: Velodyne VLP-16 (or Puck Hi-Res) + Xsens MTi.
# Every value below equals the built-in default (tests/core checks it), so this file is also
# the reference for the defaults. Units are SI unless stated. Override any key on the command
# line with --set key=value (value parsed as YAML), e.g. --set lidar.cut_azimuth_deg=180.
# Key reference: docs/config.md. Unknown keys, wrong types and out-of-range values are errors.

lidar:
  model: vlp16                  # vlp16 | vlp16_hires | rs16; wins over the packet's product byte
  bind_address: "0.0.0.0"       # local IPv4 address the UDP sockets bind to
  port: 2368                    # UDP port of the data packets (1206-byte payloads)
  aux_port: 8308                # UDP port of the position (GPS/PPS) packets
  sensor_address: "192.168.1.201"  # only datagrams from this IPv4 source are accepted ("" = any)
  min_range: 0.4                # m; returns closer than this are dropped
  max_range: 130                # m; returns farther than this are dropped
  cut_azimuth_deg: 0            # deg in [0, 360); a revolution ends where the azimuth crosses this
  max_columns: 4000             # firings per revolution a scan buffer holds (300 rpm: 3617)
  scan_pool_size: 8             # scan buffers allocated at start-up (count)
  receive_buffer_bytes: 4194304 # bytes; SO_RCVBUF requested for the lidar socket
  vertical_angles_deg: []       # deg; RS-16 only: fallback elevations in channel order ([] = nominal)
  rs16_distance_resolution: 0.005  # m per LSB; RS-16 only (0.005 new firmware, 0.01 old)
  max_returns: 2                # returns per firing the scan buffers are sized for (1 or 2)
  max_scan_duration_s: 0.3      # s; a scan is cut after this even without crossing the cut azimuth
  max_clock_offset_s: 0.25      # s; |sensor - receive clock| above this = not GPS locked (docs/time.md)

imu:
  device: "/dev/ttyUSB0"        # serial device of the MTi
  baud: 115200                  # bit/s
  rate_hz: 400                  # Hz; inertial output rate configured on the device
  configure_device: true        # send GoToConfig / SetOutputConfiguration / GoToMeasurement at start
  clock_segment_s: 1            # s; SampleTimeFine offset estimator keeps one minimum per segment
  clock_segments: 16            # count; segment minima in the offset/drift fit (16 s history)
  clock_jump_s: 0.5             # s; an offset change beyond this is a device reset / clock step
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
  destination: "127.0.0.1:9870" # host:port the pose datagrams are sent to (UDP)
  format: linsd                 # linsd | mavlink (ODOMETRY)

mapping:
  enabled: true                 # run the map-refined odometry (MRO) stage
  loop_closure: false           # close loops when a visited place is seen again
  local_radius: 80              # m; local map kept around the vehicle (memory is bounded)
  keyframe_distance: 1          # m travelled between map keyframes
  keyframe_angle_deg: 8.6       # deg turned between map keyframes
  map_path: "map.pcd"           # map written by linsd run on SIGUSR1 and at shutdown
