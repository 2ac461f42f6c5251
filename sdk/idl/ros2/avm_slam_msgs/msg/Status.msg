# avm-slam's status (docs/dds.md). Same fields, same order as sdk/idl/avm_slam_msgs.idl.
std_msgs/Header header          # data stamp of the newest frame; frame_id "map"
bool initialized                # every sensor the fusion mode needs has data
string waiting_for              # before initialization: the sensors still missing, e.g. "imu"
string fusion_mode              # the fusion plugin, e.g. "imu_wheel"
string tracking_state           # "waiting", "tracking", "predicting" or "finished"
uint32 frames                   # frames with a pose
uint32 keyframes
uint32 submaps                  # frozen submaps in the global map
uint32 loops                    # accepted loop closures
uint32 optimizations            # global optimizations so far
builtin_interfaces/Time last_optimization_stamp  # data stamp; 0 before one
float64 last_optimization_s     # wall time the last global optimization took [s]
uint64 published_samples        # written to DDS, all topics
uint64 dropped_samples          # dropped by the publishing queue (oldest first) when full
uint64 refused_samples          # refused before the wire: NaN or non-unit quaternion
