# One person the processing station tracks: an entry of OUT/victims.json.
std_msgs/Header header   # stamp and frame_id of the thermal image this state was measured on
int32 id                 # victim (track) id, as in victims.json and events.sqlite
sensor_msgs/RegionOfInterest box   # bounding box in image pixels
string verdict           # alive | no-vital-signs | undetermined
float32 confidence       # confidence of the verdict, 0..1
float32 heart_rate_bpm   # pulse, beats per minute; NaN when not measured
float32 heart_rate_confidence      # 0..1; NaN when not measured
float32 breathing_rate_bpm         # breaths per minute; NaN when not measured
float32 breathing_confidence       # 0..1; NaN when not measured
float32 peak_skin_c      # hottest skin temperature, Celsius; NaN when the image is not radiometric
float64 first_seen_s     # seconds since the start of the session
float64 last_seen_s
