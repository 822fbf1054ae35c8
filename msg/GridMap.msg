# Field for field the definition of grid_map_msgs/GridMap (ROS 1): md5sum 95681e052b1f73bf87b7eb984382b401.
# Layout as grid_map: each layer a column-major Float32MultiArray, dim[0].label = "column_index",
# dim[1].label = "row_index", cell (0,0) at the +x,+y corner of the map.

# Grid map header
GridMapInfo info

# Grid map layer names.
string[] layers

# Grid map basic layer names (optional). The basic layers
# determine which layers from `layers` need to be valid
# in order for a cell of the grid map to be valid.
string[] basic_layers

# Grid map data.
std_msgs/Float32MultiArray[] data

# Row start index (default 0).
uint16 outer_start_index

# Column start index (default 0).
uint16 inner_start_index
