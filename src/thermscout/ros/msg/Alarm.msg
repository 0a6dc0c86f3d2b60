# An alarm the station raised: a row of the alarms table of OUT/events.sqlite.
std_msgs/Header header   # stamp and frame_id of the thermal image that raised it
int64 id                 # alarm id in events.sqlite (acknowledge it by this id)
int64 session_id
int32 victim_id
string kind              # person (k-of-n detections fired) | alive (vital signs confirmed)
string verdict           # alive | no-vital-signs | undetermined
sensor_msgs/RegionOfInterest box   # bounding box in image pixels
uint32 frame             # index of the image in the session
float32 temp_max_c       # hottest pixel in the box, Celsius; NaN when not radiometric
float32 temp_mean_c      # mean of the box, Celsius; NaN when not radiometric
float32 peak_skin_c      # NaN when not radiometric or not measured
float32 heart_rate_bpm   # NaN when not measured
float32 breathing_rate_bpm         # NaN when not measured
string clip              # clip path relative to the output directory; empty when none
