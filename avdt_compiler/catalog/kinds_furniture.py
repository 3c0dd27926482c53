"""Stage catalog: the kind table for furniture, room elements and bathroom fixtures (pure data).

Columns: name, dims (w, d, h) in metres, recipe, size source, synonyms, then category, typical
mass (kg), material, colour and flags. surface_height is the holding surface as a fraction of
the height (a chair seat at 0.46 m of 0.85 m); inner_floor the container's inner bottom likewise.
"""

from __future__ import annotations

from .spec import IKEA, ISO5970, MAKER, NEUFERT, k

F = "furniture"

SPECS = [
    # Tables and desks (Neufert: dining tables 0.72–0.76 m high, 0.8–0.9 m deep, 0.6 m per seat).
    k("table", (1.2, 0.8, 0.75), "table", NEUFERT, "kitchen table, work table, worktable", cat=F, mass=30,
      material="wood", surface=True),
    k("dining table", (1.8, 0.9, 0.75), "table", NEUFERT, "dinner table, dinning table, banquet table", cat=F,
      mass=45, material="wood", surface=True, p={"top": 0.045, "leg": 0.07}),
    k("coffee table", (1.1, 0.6, 0.45), "table", IKEA, "cocktail table, low table, tea table", cat=F, mass=18,
      material="wood", surface=True, p={"leg": 0.05}),
    k("side table", (0.5, 0.5, 0.55), "table", IKEA, "end table, lamp table, occasional table", cat=F, mass=7,
      material="wood", surface=True, p={"leg": 0.04, "top": 0.03}),
    k("round table", (0.9, 0.9, 0.75), "round_table", NEUFERT, "bistro table, cafe table, pedestal table", cat=F,
      mass=20, material="wood", surface=True),
    k("desk", (1.4, 0.7, 0.75), "desk", NEUFERT, "writing desk, office desk, computer desk, work desk, bureau",
      cat=F, mass=40, material="wood", color="light wood", surface=True),
    k("nightstand", (0.45, 0.4, 0.55), "cabinet", IKEA, "bedside table, night table, bedside cabinet", cat=F,
      mass=12, material="wood", surface=True, p={"fronts": "drawers", "n": 2}),
    # Seating (ISO 5970 size 6 / adult: seat height 0.46 m; sofas: Neufert seat height 0.40–0.45 m).
    k("chair", (0.45, 0.5, 0.85), "chair", ISO5970, "dining chair, kitchen chair, wooden chair, side chair", cat=F,
      mass=6, material="wood", surface=True, surface_height=0.54),
    k("armchair", (0.85, 0.85, 0.9), "sofa", IKEA, "easy chair, lounge chair, club chair, recliner, wing chair",
      cat=F, mass=30, material="fabric", color="teal", surface=True, surface_height=0.5, p={"seats": 1}),
    k("sofa", (2.1, 0.9, 0.85), "sofa", NEUFERT, "couch, settee, divan, sofa bed, chesterfield", cat=F, mass=60,
      material="fabric", color="grey", surface=True, surface_height=0.52, p={"seats": 3}),
    k("loveseat", (1.5, 0.9, 0.85), "sofa", IKEA, "love seat, two-seater, small sofa", cat=F, mass=45,
      material="fabric", color="beige", surface=True, surface_height=0.52, p={"seats": 2}),
    k("office chair", (0.65, 0.65, 1.05), "office_chair", MAKER, "desk chair, swivel chair, computer chair", cat=F,
      mass=15, material="fabric", color="black", surface=True, surface_height=0.46),
    k("stool", (0.38, 0.38, 0.45), "stool", ISO5970, "footstool, step stool, milking stool", cat=F, mass=3,
      material="wood", surface=True),
    k("bar stool", (0.4, 0.4, 0.75), "stool", IKEA, "barstool, counter stool, high stool", cat=F, mass=6,
      material="wood", color="dark wood", surface=True),
    k("bench", (1.5, 0.6, 0.8), "bench", NEUFERT, "park bench, garden bench, seat bench", cat=F, mass=35,
      material="wood", surface=True, surface_height=0.56),
    k("ottoman", (0.5, 0.5, 0.42), "cushion", IKEA, "pouf, pouffe, hassock, footrest", cat=F, mass=5,
      material="fabric", color="burgundy", surface=True, p={"roundness": 0.25}),
    # Beds (Neufert: double 1.6 × 2.0 m, mattress top 0.45–0.55 m).
    k("bed", (1.6, 2.1, 1.0), "bed", NEUFERT, "double bed, queen bed, king bed, bedstead", cat=F, mass=70,
      material="wood", color="blue", surface=True, surface_height=0.55),
    k("single bed", (0.95, 2.05, 0.9), "bed", NEUFERT, "twin bed, cot, bunk", cat=F, mass=45, material="wood",
      color="green", surface=True, surface_height=0.58),
    # Storage furniture (IKEA PAX/MALM/BILLY/KALLAX typical sizes).
    k("wardrobe", (1.0, 0.6, 2.0), "cabinet", IKEA, "closet, armoire, clothes cupboard, wardrobe closet", cat=F,
      mass=80, material="wood", color="light wood", surface=True, p={"n": 2, "plinth": 0.08}),
    k("cabinet", (0.8, 0.45, 0.9), "cabinet", IKEA, "cupboard, sideboard, credenza, buffet, kitchen cabinet",
      cat=F, mass=35, material="wood", surface=True),
    k("dresser", (1.0, 0.5, 0.8), "cabinet", IKEA, "chest of drawers, commode, drawers, dressing table", cat=F,
      mass=45, material="wood", color="white", surface=True, p={"fronts": "drawers", "n": 3}),
    k("bookcase", (0.8, 0.3, 1.9), "shelving", IKEA, "bookshelf, bookshelves, book shelf, bookstand", cat=F,
      mass=35, material="wood", surface=True, p={"shelves": 6, "books": True}),
    k("shelving", (1.2, 0.4, 1.1), "shelving", IKEA, "shelving unit, shelf unit, etagere, open shelf",
      cat=F, mass=30, material="wood", color="white", surface=True, p={"shelves": 3}),
    k("shelf", (0.8, 0.3, 0.8), "shelving", IKEA, "standing shelf, small shelf, cubby", cat=F, mass=15,
      material="wood", color="light wood", surface=True, p={"shelves": 3}),
    k("wall shelf", (0.8, 0.22, 0.2), "wall_shelf", IKEA, "floating shelf, wall-mounted shelf, ledge, wallshelf",
      cat=F, mass=3, material="wood", surface=True, hangs=True),
    k("rack", (0.9, 0.4, 1.5), "rack", MAKER, "shelf rack, storage rack, metal shelf, shelving rack, wire shelf",
      cat=F, mass=12, material="metal", color="silver", surface=True),
    k("tv stand", (1.4, 0.4, 0.5), "cabinet", IKEA, "tv bench, tv cabinet, media console, lowboard, tv table",
      cat=F, mass=30, material="wood", color="black", surface=True, p={"n": 3}),
    k("counter", (1.8, 0.65, 0.92), "cabinet", NEUFERT, "kitchen counter, countertop, worktop, kitchen island, bar",
      cat=F, mass=90, material="wood", color="white", surface=True, p={"n": 3, "countertop": 0.04, "plinth": 0.1}),
    k("filing cabinet", (0.45, 0.6, 1.3), "cabinet", MAKER, "file cabinet, filing drawers", cat=F, mass=40,
      material="metal", color="grey", surface=True, p={"fronts": "drawers", "n": 4, "plinth": 0.02}),
    # Kitchen and laundry appliances (EN 1116 kitchen module: 0.6 m wide, 0.6 m deep, 0.85–0.9 m high).
    k("fridge", (0.6, 0.65, 1.8), "cabinet", MAKER, "refrigerator, freezer, fridge freezer, icebox", cat=F,
      mass=70, material="metal", color="white", surface=True, p={"fronts": "fridge", "plinth": 0.03}),
    k("stove", (0.6, 0.6, 0.85), "cabinet", MAKER, "cooker, oven, range, kitchen stove, hob", cat=F, mass=50,
      material="metal", color="white", surface=True, p={"n": 1, "burners": True, "plinth": 0.05}),
    k("dishwasher", (0.6, 0.6, 0.85), "cabinet", MAKER, "dish washer", cat=F, mass=45, material="metal",
      color="silver", surface=True, p={"fronts": "drawers", "n": 1, "plinth": 0.08}),
    k("washing machine", (0.6, 0.6, 0.85), "appliance_round_door", MAKER, "washer, dryer, tumble dryer", cat=F,
      mass=70, material="metal", color="white", surface=True),
    k("sink", (0.6, 0.48, 0.9), "sink", NEUFERT, "washbasin, wash basin, basin, kitchen sink, vanity, washstand",
      cat=F, mass=30, material="ceramic", color="light wood", container=True, inner_floor=0.645),
    # Floor coverings (flat: others stand on them).
    k("carpet", (2.4, 1.7, 0.015), "flat", IKEA, "area rug, floor carpet, carpeting", cat=F, mass=8,
      material="wool", color="burgundy", flat=True, surface=True),
    k("rug", (1.6, 1.0, 0.012), "flat", IKEA, "runner, persian rug, throw rug", cat=F, mass=4, material="wool",
      color="navy", flat=True, surface=True),
    k("mat", (0.8, 0.5, 0.01), "flat", MAKER, "doormat, door mat, bath mat, floor mat, yoga mat", cat=F, mass=1.5,
      material="rubber", color="brown", flat=True, surface=True, p={"border": False}),
    # Wall and room elements (hangs: static when placed above something).
    k("mirror", (0.5, 0.4, 1.6), "mirror", IKEA, "standing mirror, floor mirror, cheval mirror, dressing mirror",
      cat=F, mass=15, material="glass", color="dark wood"),
    k("wall mirror", (0.6, 0.03, 0.8), "mirror", IKEA, "bathroom mirror, hanging mirror", cat=F, mass=6,
      material="glass", color="silver", hangs=True, p={"feet": False}),
    k("picture", (0.6, 0.03, 0.45), "picture", IKEA, "painting, frame, picture frame, photo, photograph, poster,"
      " artwork, canvas, print", cat="decor", mass=2, material="wood", color="teal", hangs=True),
    k("whiteboard", (1.2, 0.03, 0.9), "picture", MAKER, "blackboard, chalkboard, board, pinboard", cat="office",
      mass=8, material="metal", color="white", hangs=True, p={"frame": 0.02}),
    k("door", (1.0, 0.15, 2.1), "door", NEUFERT, "doorway, front door, back door", cat=F, mass=30,
      material="wood", color="light wood"),
    k("window", (1.2, 0.15, 1.3), "window", NEUFERT, "windowpane, window frame, casement", cat=F, mass=25,
      material="wood", color="white", hangs=True),
    k("fireplace", (1.5, 0.5, 1.1), "fireplace", NEUFERT, "hearth, mantelpiece, mantel, fire place, chimneypiece",
      cat=F, mass=500, material="brick", color="brick", surface=True),
    k("heater", (0.8, 0.1, 0.6), "radiator", MAKER, "radiator, space heater, heating radiator, convector", cat=F,
      mass=20, material="metal", color="white"),
    k("bathtub", (1.7, 0.75, 0.6), "bathtub", NEUFERT, "bath, tub, bath tub", cat=F, mass=40, material="ceramic",
      color="white", container=True, inner_floor=0.1),
    k("toilet", (0.4, 0.68, 0.8), "toilet", NEUFERT, "wc, loo, commode toilet, water closet", cat=F, mass=25,
      material="ceramic", color="white", surface=True, surface_height=0.52),
    k("piano", (1.5, 0.6, 1.25), "piano", MAKER, "upright piano, pianoforte, keyboard piano", cat=F, mass=230,
      material="wood", color="black", surface=True),
]
