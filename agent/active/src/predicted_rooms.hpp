#pragma once
// Where the agent stands, by the floor its egocentric model predicts (preset paper, no decoded
// tiles): in these mazes a room is at least two cells wide and every way out of it is a passage
// one cell wide between walls (REFERENCE.md §1.3). So a room cell is a floor cell in a 2x2 block
// of floor, and floor joined through such cells is one room; a room seen through a door stays
// apart from the room it was seen from, the passage lying between them. A 2x2 block asks for
// three neighbours at once, so one side wall the model mistook for floor does not open a
// corridor into a room.
#include "places.hpp"
#include "predicted_floor.hpp"
#include "rooms.hpp"

namespace haif::active {

bool predicted_room_cell(const PredictedFloor& floor, int x, int y);

// Whether `place` still has a cell, stood on in a room, that the floor now predicted calls room
// floor: a corridor cell taken for room floor for one step (a side wall mistaken for floor, put
// right by the next look) gives its place no room.
bool place_has_predicted_room(const PredictedFloor& floor, const Places& places, int place);

// The room is searched from the agent's cell outwards over cells fewer than `extent` cells off in
// each axis: the model's guesses about cells far off (a corridor's side walls seen from a room)
// would otherwise join rooms the agent never walked between. A window round the agent, not a box
// grown from it: a box grown first towards a wall the model took for floor stopped short of the
// room's far side, so a room entered at a corner lost the place that stood there (validation
// 4x4, 90000..90019: place graph equal 16 of 20 that way, 19 of 20 this way).
RoomCue predicted_room_cue(const PredictedFloor& floor, const Places& places, const env::Pose& pose, int extent);

}  // namespace haif::active
