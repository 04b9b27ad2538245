# A primitive action for the robot. Length must equal the robot's action dim; values finite.
Header header
float64[] data
