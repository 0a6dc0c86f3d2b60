# Everyone the station tracks after one thermal image (published once per processed image).
std_msgs/Header header   # stamp and frame_id of that image
uint32 frame             # index of the image in the station's session
string mode              # detection mode used on it: still | moving
Victim[] victims
