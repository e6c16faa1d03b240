# Household: one robot with two hands in a home, at the scale of the VirtualHome household
# task set used by OBTEA (IJCAI 2024) and BT Expansion (AAAI 2021).
#
# The robot walks to places (furniture, containers, appliances, devices), grabs items from
# surfaces and takes them out of open containers with either hand, puts them on surfaces or
# into containers they fit in, opens and closes containers, switches devices and appliances
# on and off, and uses what it holds: pours a drink from one hand into a dish held by the
# other, cuts food with the knife, wipes with a rag, washes dishes at the faucet, eats,
# drinks, dresses, reads. Walking to a place leaves every other place (`not near(self, _)`:
# a delete over every place), and needs the robot to be standing.
#
# `goal` is the default task; `tasks:` lists the household goals (single atoms and
# conjunctions of two to four): `btsynth generate domains/household.yaml --task N`.
domain: household
types:
  - agent
  - place
  - item
  - {surface: place}
  - {seat: surface}
  - {container: place}
  - {appliance: container}
  - {device: place}
  - {food: item}
  - {drink: item}
  - {dish: item}
  - {utensil: item}
  - {rag: item}
  - {clothes: item}
  - {readable: item}
  - {gadget: item}
objects:
  agent: [self]
  surface: [kitchen_table, kitchen_counter, coffee_table, desk, bookshelf, nightstand]
  seat: [sofa, chair, bed]
  container: [fridge, kitchen_cabinet, bathroom_cabinet, wardrobe, trash_can]
  appliance: [microwave, oven, dishwasher, washing_machine]
  device: [tv, lamp, computer, radio, faucet]
  food: [chips, apple, bread, cupcake, salmon, banana, cereal, cheese]
  drink: [milk, juice, wine]
  dish: [plate, bowl, mug, glass]
  utensil: [knife, fork, spoon]
  rag: [towel, sponge]
  clothes: [shirt, pants, socks]
  readable: [book, magazine]
  gadget: [remote_control, phone, toothbrush]
predicates:
  near: {a: agent, p: place}
  sitting: {a: agent}
  sitting_on: {a: agent, s: seat}
  left_free: {a: agent}
  right_free: {a: agent}
  holding_left: {a: agent, i: item}
  holding_right: {a: agent, i: item}
  on: {i: item, s: surface}
  inside: {i: item, c: container}
  open: {c: container}
  switched_on: {p: place}
  plugged_in: {a: appliance}
  hot: {f: food}
  sliced: {f: food}
  eaten: {f: food}
  drunk: {d: drink}
  filled: {v: dish}
  clean: {i: item}
  wiped: {s: surface}
  wearing: {a: agent, c: clothes}
  has_read: {b: readable}
  watched: {d: device}
  teeth_brushed: {a: agent}
  fits_in: {i: item, c: container}      # static: the item may be put into the container
  heats: {a: appliance}                 # static: the appliance heats food put inside
  cleans: {a: appliance}                # static: the appliance cleans what is inside
  screen: {d: device}                   # static: the device can be watched
skills:
  Walk:
    parameters: {p: place}
    preconditions: [not near(self, p), not sitting(self)]
    effects: [not near(self, _), near(self, p)]
    cost: 10
  SitOn:
    parameters: {s: seat}
    preconditions: [near(self, s), not sitting(self)]
    effects: [sitting(self), sitting_on(self, s)]
    cost: 3
  StandUp:
    parameters: {s: seat}
    preconditions: [sitting_on(self, s)]
    effects: [not sitting(self), not sitting_on(self, s)]
    cost: 3
  Heat:
    parameters: {f: food, a: appliance}
    preconditions: [heats(a), inside(f, a), switched_on(a), near(self, a)]
    effects: [hot(f)]
    cost: 8
  CleanIn:
    parameters: {i: item, a: appliance}
    preconditions: [cleans(a), inside(i, a), switched_on(a), near(self, a)]
    effects: [clean(i)]
    cost: 10
  Watch:
    parameters: {d: device}
    preconditions: [screen(d), switched_on(d), sitting(self)]
    effects: [watched(d)]
    cost: 10
  LeftGrab:
    parameters: {i: item, s: surface}
    preconditions: [near(self, s), on(i, s), left_free(self)]
    effects: [holding_left(self, i), not on(i, s), not left_free(self)]
    cost: 5
  LeftTake:
    parameters: {i: item, c: container}
    preconditions: [near(self, c), open(c), inside(i, c), left_free(self)]
    effects: [holding_left(self, i), not inside(i, c), not left_free(self)]
    cost: 5
  LeftPut:
    parameters: {i: item, s: surface}
    preconditions: [near(self, s), holding_left(self, i)]
    effects: [on(i, s), left_free(self), not holding_left(self, i)]
    cost: 5
  LeftPutIn:
    parameters: {i: item, c: container}
    preconditions: [near(self, c), open(c), fits_in(i, c), holding_left(self, i)]
    effects: [inside(i, c), left_free(self), not holding_left(self, i)]
    cost: 5
  LeftOpen:
    parameters: {c: container}
    preconditions: [near(self, c), not open(c), not switched_on(c), left_free(self)]
    effects: [open(c)]
    cost: 4
  LeftClose:
    parameters: {c: container}
    preconditions: [near(self, c), open(c), left_free(self)]
    effects: [not open(c)]
    cost: 4
  LeftSwitchOn:
    parameters: {d: device}
    preconditions: [near(self, d), not switched_on(d), left_free(self)]
    effects: [switched_on(d)]
    cost: 3
  LeftSwitchOff:
    parameters: {d: device}
    preconditions: [near(self, d), switched_on(d), left_free(self)]
    effects: [not switched_on(d)]
    cost: 3
  LeftStart:
    parameters: {a: appliance}
    preconditions: [near(self, a), plugged_in(a), not open(a), not switched_on(a), left_free(self)]
    effects: [switched_on(a)]
    cost: 3
  LeftStop:
    parameters: {a: appliance}
    preconditions: [near(self, a), switched_on(a), left_free(self)]
    effects: [not switched_on(a)]
    cost: 3
  LeftPlugIn:
    parameters: {a: appliance}
    preconditions: [near(self, a), not plugged_in(a), left_free(self)]
    effects: [plugged_in(a)]
    cost: 3
  LeftUnplug:
    parameters: {a: appliance}
    preconditions: [near(self, a), plugged_in(a), not switched_on(a), left_free(self)]
    effects: [not plugged_in(a)]
    cost: 3
  LeftPour:
    parameters: {d: drink, v: dish}
    preconditions: [holding_left(self, d), holding_right(self, v)]
    effects: [filled(v)]
    cost: 4
  LeftCut:
    parameters: {f: food, s: surface}
    preconditions: [holding_left(self, knife), near(self, s), on(f, s)]
    effects: [sliced(f)]
    cost: 6
  LeftWipe:
    parameters: {r: rag, s: surface}
    preconditions: [holding_left(self, r), near(self, s)]
    effects: [wiped(s)]
    cost: 6
  LeftWash:
    parameters: {v: dish}
    preconditions: [holding_left(self, v), near(self, faucet), switched_on(faucet)]
    effects: [clean(v)]
    cost: 6
  LeftEat:
    parameters: {f: food}
    preconditions: [holding_left(self, f), sitting(self)]
    effects: [eaten(f), left_free(self), not holding_left(self, f)]
    cost: 8
  LeftDrink:
    parameters: {d: drink}
    preconditions: [holding_left(self, d)]
    effects: [drunk(d)]
    cost: 5
  LeftWear:
    parameters: {c: clothes}
    preconditions: [holding_left(self, c), clean(c), not sitting(self)]
    effects: [wearing(self, c), left_free(self), not holding_left(self, c)]
    cost: 7
  LeftTakeOff:
    parameters: {c: clothes}
    preconditions: [wearing(self, c), left_free(self)]
    effects: [holding_left(self, c), not wearing(self, c), not left_free(self)]
    cost: 7
  LeftRead:
    parameters: {b: readable}
    preconditions: [holding_left(self, b), sitting(self), switched_on(lamp)]
    effects: [has_read(b)]
    cost: 10
  LeftBrushTeeth:
    parameters: {}
    preconditions: [holding_left(self, toothbrush), near(self, faucet), switched_on(faucet)]
    effects: [teeth_brushed(self)]
    cost: 6
  LeftHand:
    parameters: {i: item}
    preconditions: [holding_left(self, i), right_free(self)]
    effects: [holding_right(self, i), left_free(self), not holding_left(self, i), not right_free(self)]
    cost: 2
  RightGrab:
    parameters: {i: item, s: surface}
    preconditions: [near(self, s), on(i, s), right_free(self)]
    effects: [holding_right(self, i), not on(i, s), not right_free(self)]
    cost: 5
  RightTake:
    parameters: {i: item, c: container}
    preconditions: [near(self, c), open(c), inside(i, c), right_free(self)]
    effects: [holding_right(self, i), not inside(i, c), not right_free(self)]
    cost: 5
  RightPut:
    parameters: {i: item, s: surface}
    preconditions: [near(self, s), holding_right(self, i)]
    effects: [on(i, s), right_free(self), not holding_right(self, i)]
    cost: 5
  RightPutIn:
    parameters: {i: item, c: container}
    preconditions: [near(self, c), open(c), fits_in(i, c), holding_right(self, i)]
    effects: [inside(i, c), right_free(self), not holding_right(self, i)]
    cost: 5
  RightOpen:
    parameters: {c: container}
    preconditions: [near(self, c), not open(c), not switched_on(c), right_free(self)]
    effects: [open(c)]
    cost: 4
  RightClose:
    parameters: {c: container}
    preconditions: [near(self, c), open(c), right_free(self)]
    effects: [not open(c)]
    cost: 4
  RightSwitchOn:
    parameters: {d: device}
    preconditions: [near(self, d), not switched_on(d), right_free(self)]
    effects: [switched_on(d)]
    cost: 3
  RightSwitchOff:
    parameters: {d: device}
    preconditions: [near(self, d), switched_on(d), right_free(self)]
    effects: [not switched_on(d)]
    cost: 3
  RightStart:
    parameters: {a: appliance}
    preconditions: [near(self, a), plugged_in(a), not open(a), not switched_on(a), right_free(self)]
    effects: [switched_on(a)]
    cost: 3
  RightStop:
    parameters: {a: appliance}
    preconditions: [near(self, a), switched_on(a), right_free(self)]
    effects: [not switched_on(a)]
    cost: 3
  RightPlugIn:
    parameters: {a: appliance}
    preconditions: [near(self, a), not plugged_in(a), right_free(self)]
    effects: [plugged_in(a)]
    cost: 3
  RightUnplug:
    parameters: {a: appliance}
    preconditions: [near(self, a), plugged_in(a), not switched_on(a), right_free(self)]
    effects: [not plugged_in(a)]
    cost: 3
  RightPour:
    parameters: {d: drink, v: dish}
    preconditions: [holding_right(self, d), holding_left(self, v)]
    effects: [filled(v)]
    cost: 4
  RightCut:
    parameters: {f: food, s: surface}
    preconditions: [holding_right(self, knife), near(self, s), on(f, s)]
    effects: [sliced(f)]
    cost: 6
  RightWipe:
    parameters: {r: rag, s: surface}
    preconditions: [holding_right(self, r), near(self, s)]
    effects: [wiped(s)]
    cost: 6
  RightWash:
    parameters: {v: dish}
    preconditions: [holding_right(self, v), near(self, faucet), switched_on(faucet)]
    effects: [clean(v)]
    cost: 6
  RightEat:
    parameters: {f: food}
    preconditions: [holding_right(self, f), sitting(self)]
    effects: [eaten(f), right_free(self), not holding_right(self, f)]
    cost: 8
  RightDrink:
    parameters: {d: drink}
    preconditions: [holding_right(self, d)]
    effects: [drunk(d)]
    cost: 5
  RightWear:
    parameters: {c: clothes}
    preconditions: [holding_right(self, c), clean(c), not sitting(self)]
    effects: [wearing(self, c), right_free(self), not holding_right(self, c)]
    cost: 7
  RightTakeOff:
    parameters: {c: clothes}
    preconditions: [wearing(self, c), right_free(self)]
    effects: [holding_right(self, c), not wearing(self, c), not right_free(self)]
    cost: 7
  RightRead:
    parameters: {b: readable}
    preconditions: [holding_right(self, b), sitting(self), switched_on(lamp)]
    effects: [has_read(b)]
    cost: 10
  RightBrushTeeth:
    parameters: {}
    preconditions: [holding_right(self, toothbrush), near(self, faucet), switched_on(faucet)]
    effects: [teeth_brushed(self)]
    cost: 6
  RightHand:
    parameters: {i: item}
    preconditions: [holding_right(self, i), left_free(self)]
    effects: [holding_left(self, i), right_free(self), not holding_right(self, i), not left_free(self)]
    cost: 2
initial: [
  near(self, kitchen_table), left_free(self), right_free(self),
  inside(chips, kitchen_cabinet), on(apple, kitchen_table), on(bread, kitchen_counter),
  inside(cupcake, fridge), inside(salmon, fridge), on(banana, kitchen_table),
  inside(cereal, kitchen_cabinet), inside(cheese, fridge), inside(milk, fridge),
  on(juice, kitchen_counter), inside(wine, kitchen_cabinet),
  inside(plate, kitchen_cabinet), on(bowl, kitchen_counter), on(mug, desk),
  inside(glass, dishwasher), on(knife, kitchen_counter), on(fork, kitchen_table),
  inside(spoon, kitchen_cabinet), inside(towel, bathroom_cabinet),
  on(sponge, kitchen_counter), inside(shirt, wardrobe), on(pants, bed),
  inside(socks, washing_machine), on(book, bookshelf), on(magazine, coffee_table),
  on(remote_control, sofa), on(phone, desk), inside(toothbrush, bathroom_cabinet),
  plugged_in(microwave), plugged_in(oven), plugged_in(dishwasher), clean(shirt),
  switched_on(lamp), heats(microwave), heats(oven), cleans(dishwasher),
  cleans(washing_machine), screen(tv), screen(computer),
  # where items fit (static)
  fits_in(chips, fridge), fits_in(apple, fridge), fits_in(bread, fridge),
  fits_in(cupcake, fridge), fits_in(salmon, fridge), fits_in(banana, fridge),
  fits_in(cereal, fridge), fits_in(cheese, fridge), fits_in(milk, fridge),
  fits_in(juice, fridge), fits_in(wine, fridge),
  fits_in(chips, kitchen_cabinet), fits_in(apple, kitchen_cabinet),
  fits_in(bread, kitchen_cabinet), fits_in(cupcake, kitchen_cabinet),
  fits_in(salmon, kitchen_cabinet), fits_in(banana, kitchen_cabinet),
  fits_in(cereal, kitchen_cabinet), fits_in(cheese, kitchen_cabinet),
  fits_in(milk, kitchen_cabinet), fits_in(juice, kitchen_cabinet),
  fits_in(wine, kitchen_cabinet), fits_in(plate, kitchen_cabinet),
  fits_in(bowl, kitchen_cabinet), fits_in(mug, kitchen_cabinet),
  fits_in(glass, kitchen_cabinet), fits_in(knife, kitchen_cabinet),
  fits_in(fork, kitchen_cabinet), fits_in(spoon, kitchen_cabinet),
  fits_in(towel, bathroom_cabinet), fits_in(sponge, bathroom_cabinet),
  fits_in(remote_control, bathroom_cabinet), fits_in(phone, bathroom_cabinet),
  fits_in(toothbrush, bathroom_cabinet),
  fits_in(shirt, wardrobe), fits_in(pants, wardrobe), fits_in(socks, wardrobe),
  fits_in(towel, wardrobe), fits_in(sponge, wardrobe),
  fits_in(chips, trash_can), fits_in(apple, trash_can), fits_in(bread, trash_can),
  fits_in(cupcake, trash_can), fits_in(salmon, trash_can), fits_in(banana, trash_can),
  fits_in(cereal, trash_can), fits_in(cheese, trash_can), fits_in(book, trash_can),
  fits_in(magazine, trash_can),
  fits_in(chips, microwave), fits_in(apple, microwave), fits_in(bread, microwave),
  fits_in(cupcake, microwave), fits_in(salmon, microwave), fits_in(banana, microwave),
  fits_in(cereal, microwave), fits_in(cheese, microwave),
  fits_in(chips, oven), fits_in(apple, oven), fits_in(bread, oven), fits_in(cupcake, oven),
  fits_in(salmon, oven), fits_in(banana, oven), fits_in(cereal, oven),
  fits_in(cheese, oven),
  fits_in(plate, dishwasher), fits_in(bowl, dishwasher), fits_in(mug, dishwasher),
  fits_in(glass, dishwasher), fits_in(knife, dishwasher), fits_in(fork, dishwasher),
  fits_in(spoon, dishwasher),
  fits_in(shirt, washing_machine), fits_in(pants, washing_machine),
  fits_in(socks, washing_machine), fits_in(towel, washing_machine),
  fits_in(sponge, washing_machine)
]
goal: [inside(chips, microwave), switched_on(microwave)]
tasks:
  - {name: t001, goal: [open(fridge)]}
  - {name: t002, goal: [wearing(self, socks)]}
  - {name: t003, goal: [inside(banana, kitchen_cabinet)]}
  - {name: t004, goal: [inside(apple, kitchen_cabinet)]}
  - {name: t005, goal: [clean(bowl)]}
  - {name: t006, goal: [on(wine, nightstand)]}
  - {name: t007, goal: [switched_on(washing_machine)]}
  - {name: t008, goal: [switched_on(dishwasher)]}
  - {name: t009, goal: [switched_on(computer)]}
  - {name: t010, goal: [clean(mug)]}
  - {name: t011, goal: [switched_on(radio)]}
  - {name: t012, goal: [wearing(self, pants)]}
  - {name: t013, goal: [switched_on(faucet)]}
  - {name: t014, goal: [filled(glass)]}
  - {name: t015, goal: [inside(glass, kitchen_cabinet)]}
  - {name: t016, goal: [eaten(banana)]}
  - {name: t017, goal: [teeth_brushed(self)]}
  - {name: t018, goal: [eaten(cereal)]}
  - {name: t019, goal: [inside(knife, kitchen_cabinet)]}
  - {name: t020, goal: [open(bathroom_cabinet)]}
  - {name: t021, goal: [has_read(book)]}
  - {name: t022, goal: [sitting_on(self, bed)]}
  - {name: t023, goal: [inside(juice, fridge)]}
  - {name: t024, goal: [on(cupcake, kitchen_counter)]}
  - {name: t025, goal: [eaten(salmon)]}
  - {name: t026, goal: [wiped(bed)]}
  - {name: t027, goal: [has_read(magazine)]}
  - {name: t028, goal: [on(cheese, coffee_table)]}
  - {name: t029, goal: [sliced(cereal)]}
  - {name: t030, goal: [drunk(juice)]}
  - {name: t031, goal: [eaten(apple)]}
  - {name: t032, goal: [inside(cupcake, oven)]}
  - {name: t033, goal: [wiped(kitchen_table)]}
  - {name: t034, goal: [switched_on(microwave)]}
  - {name: t035, goal: [hot(apple)]}
  - {name: t036, goal: [on(phone, bed)]}
  - {name: t037, goal: [drunk(milk)]}
  - {name: t038, goal: [wearing(self, shirt)]}
  - {name: t039, goal: [watched(tv)]}
  - {name: t040, goal: [eaten(cupcake)]}
  - {name: t041, goal: [eaten(salmon), on(sponge, sofa), teeth_brushed(self), wiped(sofa)]}
  - {name: t042, goal: [inside(sponge, wardrobe), sitting_on(self, chair), hot(chips)]}
  - {name: t043, goal: [wiped(kitchen_table), clean(socks), wiped(bed)]}
  - {name: t044, goal: [on(milk, bed), sliced(banana)]}
  - {name: t045, goal: [watched(tv), sliced(cheese)]}
  - {name: t046, goal: [on(sponge, bookshelf), sliced(chips), inside(shirt, washing_machine)]}
  - {name: t047, goal: [wiped(nightstand), on(wine, nightstand), eaten(cheese), watched(tv)]}
  - {name: t048, goal: [wiped(kitchen_table), inside(remote_control, bathroom_cabinet)]}
  - {name: t049, goal: [teeth_brushed(self), open(washing_machine)]}
  - {name: t050, goal: [sitting_on(self, chair), clean(glass), switched_on(tv), wearing(self, socks)]}
  - {name: t051, goal: [watched(tv), inside(phone, bathroom_cabinet), eaten(cereal)]}
  - {name: t052, goal: [switched_on(dishwasher), on(magazine, desk)]}
  - {name: t053, goal: [eaten(cupcake), inside(bread, kitchen_cabinet)]}
  - {name: t054, goal: [eaten(bread), switched_on(radio)]}
  - {name: t055, goal: [sitting_on(self, sofa), clean(glass)]}
  - {name: t056, goal: [filled(bowl), clean(socks)]}
  - {name: t057, goal: [wearing(self, shirt), drunk(juice)]}
  - {name: t058, goal: [eaten(bread), filled(plate), filled(mug)]}
  - {name: t059, goal: [switched_on(tv), eaten(banana), wiped(coffee_table)]}
  - {name: t060, goal: [watched(tv), inside(sponge, wardrobe)]}
  - {name: t061, goal: [sliced(cheese), eaten(salmon)]}
  - {name: t062, goal: [eaten(cheese), wiped(bed), inside(banana, trash_can)]}
  - {name: t063, goal: [drunk(juice), watched(tv), eaten(apple)]}
  - {name: t064, goal: [switched_on(computer), has_read(magazine)]}
  - {name: t065, goal: [wiped(nightstand), sliced(cheese)]}
  - {name: t066, goal: [on(toothbrush, sofa), inside(juice, fridge), switched_on(oven)]}
  - {name: t067, goal: [switched_on(dishwasher), inside(glass, kitchen_cabinet), inside(knife, kitchen_cabinet), teeth_brushed(self)]}
  - {name: t068, goal: [open(oven), filled(bowl)]}
  - {name: t069, goal: [hot(cereal), teeth_brushed(self), drunk(wine), wiped(chair)]}
  - {name: t070, goal: [sliced(cereal), clean(mug)]}
  - {name: t071, goal: [sliced(banana), on(magazine, bookshelf), switched_on(tv)]}
  - {name: t072, goal: [wearing(self, socks), hot(salmon)]}
  - {name: t073, goal: [switched_on(faucet), switched_on(washing_machine)]}
  - {name: t074, goal: [switched_on(faucet), clean(bowl)]}
  - {name: t075, goal: [teeth_brushed(self), open(washing_machine), has_read(magazine), switched_on(microwave)]}
  - {name: t076, goal: [inside(plate, dishwasher), wearing(self, pants)]}
  - {name: t077, goal: [teeth_brushed(self), watched(tv), sliced(banana), clean(glass)]}
  - {name: t078, goal: [teeth_brushed(self), wiped(kitchen_table), drunk(wine), watched(tv)]}
  - {name: t079, goal: [filled(plate), on(mug, kitchen_table)]}
  - {name: t080, goal: [inside(apple, oven), has_read(magazine), clean(bowl), open(washing_machine)]}
  - {name: t081, goal: [on(salmon, bed), switched_on(microwave), eaten(chips)]}
  - {name: t082, goal: [on(towel, chair), switched_on(computer)]}
  - {name: t083, goal: [wearing(self, socks), wiped(desk)]}
  - {name: t084, goal: [filled(mug), teeth_brushed(self)]}
  - {name: t085, goal: [inside(cupcake, trash_can), wiped(bookshelf), sliced(apple)]}
  - {name: t086, goal: [inside(fork, kitchen_cabinet), switched_on(washing_machine), inside(magazine, trash_can)]}
  - {name: t087, goal: [sitting_on(self, bed), wiped(desk)]}
  - {name: t088, goal: [drunk(wine), clean(bowl)]}
  - {name: t089, goal: [open(kitchen_cabinet), on(juice, desk)]}
  - {name: t090, goal: [on(towel, coffee_table), watched(tv)]}
  - {name: t091, goal: [switched_on(tv), inside(fork, kitchen_cabinet), clean(glass)]}
  - {name: t092, goal: [drunk(juice), sitting_on(self, sofa)]}
  - {name: t093, goal: [has_read(book), teeth_brushed(self), eaten(chips)]}
  - {name: t094, goal: [sliced(bread), switched_on(faucet), clean(glass)]}
  - {name: t095, goal: [wiped(nightstand), wiped(kitchen_counter), inside(milk, kitchen_cabinet), sitting_on(self, sofa)]}
  - {name: t096, goal: [inside(cereal, trash_can), sliced(apple)]}
  - {name: t097, goal: [clean(bowl), inside(phone, bathroom_cabinet), filled(glass)]}
  - {name: t098, goal: [watched(tv), teeth_brushed(self)]}
  - {name: t099, goal: [on(salmon, kitchen_counter), drunk(juice)]}
  - {name: t100, goal: [wearing(self, pants), eaten(chips)]}
  - {name: t101, goal: [on(bowl, kitchen_table), on(knife, nightstand)]}
  - {name: t102, goal: [clean(glass), sitting_on(self, bed), switched_on(tv)]}
  - {name: t103, goal: [hot(cereal), sliced(cheese)]}
  - {name: t104, goal: [switched_on(oven), hot(cheese), hot(cupcake)]}
  - {name: t105, goal: [clean(glass), switched_on(faucet)]}
  - {name: t106, goal: [teeth_brushed(self), switched_on(microwave), inside(cereal, fridge)]}
  - {name: t107, goal: [on(pants, desk), hot(chips), inside(banana, kitchen_cabinet)]}
  - {name: t108, goal: [sitting_on(self, bed), sliced(cupcake)]}
  - {name: t109, goal: [inside(pants, wardrobe), wearing(self, shirt), switched_on(tv)]}
  - {name: t110, goal: [on(sponge, bookshelf), open(oven)]}
  - {name: t111, goal: [on(fork, kitchen_counter), sliced(chips), inside(spoon, dishwasher)]}
  - {name: t112, goal: [open(microwave), on(bowl, coffee_table), inside(fork, kitchen_cabinet), switched_on(oven)]}
  - {name: t113, goal: [teeth_brushed(self), open(microwave), inside(fork, kitchen_cabinet), on(mug, coffee_table)]}
  - {name: t114, goal: [has_read(magazine), inside(socks, wardrobe), drunk(juice)]}
  - {name: t115, goal: [switched_on(faucet), on(juice, coffee_table)]}
  - {name: t116, goal: [switched_on(oven), drunk(juice), filled(glass)]}
  - {name: t117, goal: [eaten(cheese), eaten(cupcake), open(washing_machine), clean(mug)]}
  - {name: t118, goal: [watched(tv), sliced(apple), clean(glass)]}
  - {name: t119, goal: [eaten(salmon), sitting_on(self, sofa), teeth_brushed(self)]}
  - {name: t120, goal: [eaten(apple), on(chips, kitchen_table), eaten(cupcake), switched_on(washing_machine)]}
