"""Stage catalog: the kind table for people, animals, plants, vehicles, buildings, street and garden objects.

Same columns as the furniture table. People's widths include the arms at rest; animals are
measured nose to tail (Y) and to the top of the head (Z).
"""

from __future__ import annotations

from .spec import AIRCRAFT, ANTHRO, BREED, FIELD, GROWTH, HOUSE, MAKER, NURSERY, RAIL, SHIP, STREET, VEHICLE, k

P, A, PL, V, B, S, G = "person", "animal", "plant", "vehicle", "building", "street", "garden"

SPECS = [
    # People (50th percentile adults: stature 1.76 m men, 1.63 m women; shoulder breadth with arms ~0.5 m).
    k("man", (0.5, 0.28, 1.76), "person", ANTHRO, "gentleman, guy, male, father, dad, husband, grandfather,"
      " old man, businessman, boyfriend", cat=P, mass=80, material="flesh", color="blue"),
    k("woman", (0.46, 0.26, 1.63), "person", ANTHRO, "lady, female, mother, mom, mum, wife, grandmother,"
      " old woman, girlfriend", cat=P, mass=65, material="flesh", color="red", p={"skirt": True}),
    k("person", (0.48, 0.27, 1.7), "person", ANTHRO, "human, people, someone, somebody, adult, worker, student,"
      " teacher, tourist, visitor, pedestrian, policeman, police officer, doctor, nurse, farmer, gardener,"
      " soldier, chef, cook, waiter, player, friend, neighbour, neighbor, stranger", cat=P,
      mass=70, material="flesh", color="green"),
    k("boy", (0.38, 0.22, 1.3), "person", GROWTH, "son, schoolboy, lad, young man", cat=P, mass=27,
      material="flesh", color="orange", p={"head": 0.15}),
    k("girl", (0.36, 0.2, 1.28), "person", GROWTH, "daughter, schoolgirl, lass, young woman", cat=P, mass=26,
      material="flesh", color="pink", p={"head": 0.15, "skirt": True}),
    k("child", (0.34, 0.2, 1.1), "person", GROWTH, "kid, toddler, infant, baby, youngster", cat=P, mass=19,
      material="flesh", color="yellow", p={"head": 0.17}),
    # Animals (shoulder heights and lengths from breed standards; a Labrador 0.57 m at the withers).
    k("dog", (0.3, 0.85, 0.65), "quadruped", BREED, "puppy, hound, labrador, terrier, retriever, poodle,"
      " dachshund, shepherd dog, doggy", cat=A, mass=30, material="flesh", color="brown",
      p={"leg": 0.46, "body": 0.28, "head": 0.24, "head_z": 0.62, "tail": 0.15, "ears": 0.06}),
    k("cat", (0.16, 0.5, 0.3), "quadruped", BREED, "kitten, kitty, tomcat, moggy", cat=A, mass=4,
      material="flesh", color="grey", p={"leg": 0.4, "body": 0.33, "head": 0.22, "head_z": 0.58, "tail": 0.2,
                                          "ears": 0.1, "snout": 0.25}),
    k("horse", (0.6, 2.4, 2.3), "quadruped", BREED, "pony, stallion, mare, foal, steed", cat=A, mass=500,
      material="flesh", color="brown", p={"leg": 0.42, "body": 0.28, "head": 0.24, "head_z": 0.72, "tail": 0.1,
                                           "ears": 0.05, "snout": 0.55}),
    k("cow", (0.7, 2.4, 1.5), "quadruped", BREED, "bull, cattle, calf, ox", cat=A, mass=600,
      material="flesh", color="white", p={"leg": 0.42, "body": 0.4, "head": 0.2, "head_z": 0.6, "tail": 0.08}),
    k("sheep", (0.45, 1.2, 1.0), "quadruped", BREED, "lamb, ram, ewe", cat=A, mass=70, material="flesh",
      color="cream", p={"leg": 0.38, "body": 0.42, "head": 0.2, "head_z": 0.6, "tail": 0.05}),
    k("goat", (0.4, 1.2, 1.0), "quadruped", BREED, "billy goat, kid goat", cat=A, mass=50, material="flesh",
      color="white", p={"leg": 0.45, "body": 0.3, "head": 0.2, "head_z": 0.65, "tail": 0.05, "ears": 0.1}),
    k("pig", (0.4, 1.2, 0.8), "quadruped", BREED, "hog, piglet, boar, swine", cat=A, mass=100, material="flesh",
      color="pink", p={"leg": 0.3, "body": 0.48, "head": 0.22, "head_z": 0.35, "tail": 0.05, "snout": 0.45}),
    k("deer", (0.4, 1.6, 1.7), "quadruped", BREED, "stag, doe, fawn, reindeer, elk, moose", cat=A, mass=80,
      material="flesh", color="brown", p={"leg": 0.5, "body": 0.22, "head": 0.2, "head_z": 0.78, "tail": 0.05,
                                            "ears": 0.08}),
    k("rabbit", (0.2, 0.35, 0.32), "rabbit", BREED, "bunny, hare", cat=A, mass=2, material="flesh",
      color="grey"),
    # A standard donkey stands 1.0–1.2 m at the withers; its long ears top the head.
    k("donkey", (0.5, 2.0, 1.6), "quadruped", BREED, "burro, jackass, jenny", cat=A, mass=250,
      material="flesh", color="grey", p={"leg": 0.42, "body": 0.28, "head": 0.24, "head_z": 0.62, "tail": 0.1,
                                          "ears": 0.12, "snout": 0.5}),
    # Grey squirrel: 0.25 m head and body, a 0.2 m bushy tail held up behind.
    k("squirrel", (0.1, 0.42, 0.28), "rodent", FIELD, "red squirrel, grey squirrel", cat=A, mass=0.5,
      material="flesh", color="brown"),
    # A 35 cm fish (a trout's or a carp's common length); trout, salmon, carp reach it through WordNet.
    k("fish", (0.06, 0.35, 0.12), "fish", FIELD, "", cat=A, mass=0.5, material="flesh", color="silver"),
    k("bird", (0.08, 0.2, 0.14), "bird", BREED, "sparrow, robin, pigeon, dove, parrot, songbird, crow, blackbird",
      cat=A, mass=0.1, material="flesh", color="brown"),
    k("duck", (0.2, 0.4, 0.35), "bird", BREED, "goose, swan, duckling, mallard", cat=A, mass=1.2,
      material="flesh", color="white", p={"leg": 0.12}),
    k("chicken", (0.25, 0.4, 0.45), "bird", BREED, "hen, rooster, chick, cockerel", cat=A, mass=2.5,
      material="flesh", color="white", p={"leg": 0.3}),
    # Plants (young garden trees as sold and planted; a conifer 6 m).
    k("tree", (3.0, 3.0, 5.0), "tree", NURSERY, "oak, maple, birch, beech, apple tree, oak tree, chestnut,"
      " deciduous tree, linden, lime tree, willow, elm, cherry tree", cat=PL, mass=800, material="plant",
      color="leaf"),
    k("pine", (2.2, 2.2, 6.0), "conifer", NURSERY, "pine tree, fir, fir tree, spruce, conifer, christmas tree,"
      " evergreen, cedar", cat=PL, mass=700, material="plant", color="dark leaf"),
    k("palm", (3.0, 3.0, 5.0), "palm", NURSERY, "palm tree, coconut tree, date palm", cat=PL, mass=400,
      material="plant", color="leaf"),
    k("bush", (1.2, 1.0, 1.0), "bush", NURSERY, "shrub, shrubbery, rosebush, rose bush", cat=PL, mass=40,
      material="plant", color="leaf"),
    k("hedge", (2.0, 0.6, 1.2), "hedge", NURSERY, "hedgerow, privet", cat=PL, mass=100, material="plant",
      color="dark leaf"),
    k("plant", (0.4, 0.4, 0.8), "potted_plant", NURSERY, "houseplant, house plant, potted plant, pot plant, fern,"
      " ficus, monstera, bonsai", cat=PL, mass=5, material="plant", color="leaf"),
    k("cactus", (0.3, 0.2, 0.5), "potted_plant", NURSERY, "succulent, cacti", cat=PL, mass=2, material="plant",
      color="green", p={"foliage": "cactus", "pot": 0.3}),
    k("flower", (0.1, 0.1, 0.45), "flower", NURSERY, "rose, tulip, daisy, sunflower, lily, blossom, bloom,"
      " orchid, carnation, poppy", cat=PL, mass=0.05, material="plant", color="red"),
    k("lawn", (3.0, 3.0, 0.03), "flat", NURSERY, "grass, turf, meadow, patch of grass", cat=PL, mass=30,
      material="plant", color="leaf", flat=True, surface=True, p={"border": False}),
    # Vehicles (VW Golf 4.28 × 1.79 × 1.46 m; Ford Model A 4.0 × 1.7 × 1.75 m; MAN TGL 7.5 t).
    k("car", (1.8, 4.3, 1.45), "car", VEHICLE, "automobile, auto, sedan, hatchback, taxi, cab, coupe, suv,"
      " estate car, station wagon, jeep", cat=V, mass=1300, material="metal", color="red"),
    k("oldtimer", (1.7, 4.0, 1.75), "oldtimer", VEHICLE, "vintage car, classic car, veteran car, antique car,"
      " old car, roadster, old-timer", cat=V, mass=1050, material="metal", color="maroon"),
    k("truck", (2.5, 7.5, 3.4), "truck", VEHICLE, "lorry, delivery truck, box truck, dump truck, pickup truck,"
      " pickup, fire truck, fire engine", cat=V, mass=7500, material="metal", color="blue"),
    k("van", (2.0, 5.3, 2.5), "car", VEHICLE, "minivan, minibus, camper, campervan, transporter, delivery van",
      cat=V, mass=2100, material="metal", color="white",
      p={"wheel": 0.35, "body": 0.45, "cabin": (0.12, 0.02), "top": (0.2, 0.02)}),
    k("bus", (2.55, 12.0, 3.2), "car", VEHICLE, "coach, school bus, city bus", cat=V,
      mass=12000, material="metal", color="yellow",
      p={"wheel": 0.5, "body": 0.4, "cabin": (0.01, 0.01), "top": (0.01, 0.01)}),
    k("bicycle", (0.6, 1.75, 1.05), "bicycle", VEHICLE, "bike, cycle, mountain bike, push bike, racing bike",
      cat=V, mass=13, material="metal", color="blue"),
    k("motorcycle", (0.8, 2.1, 1.1), "motorcycle", VEHICLE, "motorbike, scooter, moped, motor bike", cat=V,
      mass=180, material="metal", color="red"),
    k("tractor", (2.0, 3.8, 2.7), "tractor", VEHICLE, "farm tractor", cat=V, mass=3500, material="metal",
      color="green"),
    # An open hull, long along y: things (and people) go in it; canoes, ferries, sailboats reach it via WordNet.
    k("boat", (1.4, 3.6, 0.6), "bowl_like", MAKER, "rowboat, rowing boat, dinghy, small boat", cat=V, mass=90,
      material="wood", color="light wood", container=True, inner_floor=0.12,
      p={"profile": ((0.55, 0), (1, 1)), "wall": 0.03, "sectors": 10}),
    # Aircraft, rail and ships: jets, gliders, tankers, submarines reach these through WordNet.
    k("airplane", (11.0, 8.28, 2.72), "airplane", AIRCRAFT, "plane, aeroplane, aircraft, light aircraft,"
      " propeller plane, prop plane", cat=V, mass=770, material="aluminium", color="white"),
    k("helicopter", (10.06, 11.66, 3.28), "helicopter", AIRCRAFT, "chopper, copter, whirlybird", cat=V, mass=680,
      material="aluminium", color="red"),
    k("train", (3.0, 19.0, 4.25), "train", RAIL, "railway train, railroad train, passenger train, freight train,"
      " railcar, railway car, railroad car, tram, streetcar, tramcar", cat=V, mass=87000, material="steel",
      color="red"),
    k("ship", (10.0, 50.0, 14.0), "ship", SHIP, "cargo ship, freighter, steamship, ocean liner,"
      " cruise ship", cat=V, mass=900000, material="steel", color="navy"),
    k("wheelbarrow", (0.65, 1.4, 0.6), "wheelbarrow", MAKER, "barrow, handcart, wheel barrow", cat=G, mass=20,
      material="metal", color="green"),
    # Buildings (Neufert; a cottage of 7 × 6 m with 3 m walls under a 45° roof).
    k("cottage", (7.0, 6.0, 6.0), "house", HOUSE, "bungalow, farmhouse, country house, chalet, lodge", cat=B,
      mass=60000, material="brick", color="cream"),
    k("house", (10.0, 8.0, 8.0), "house", HOUSE, "home, building, villa, residence, townhouse, mansion", cat=B,
      mass=150000, material="brick", color="white", p={"walls": 0.62, "floors": 2}),
    k("shed", (2.5, 2.0, 2.3), "house", HOUSE, "garden shed, hut, cabin, shack, tool shed, barn", cat=B, mass=800,
      material="wood", color="wood", p={"walls": 0.7, "overhang": 0.1, "chimney": False}),
    k("doghouse", (0.8, 1.0, 0.8), "house", MAKER, "kennel, dog house, dog kennel", cat=B, mass=25,
      material="wood", color="red", p={"walls": 0.6, "overhang": 0.05, "chimney": False, "windows": False}),
    # A round tower the size of a small lighthouse or a farm silo (Ø 4–6 m, 15–25 m high).
    k("tower", (5.0, 5.0, 20.0), "tower", "small lighthouse / farm silo typical (Ø 4–6 m, 15–25 m high)",
      "watchtower, watch tower, water tower, bell tower, clock tower, round tower, turret", cat=B, mass=300000,
      material="stone", color="white"),
    k("tent", (2.2, 2.5, 1.4), "tent", MAKER, "camping tent, marquee", cat=B, mass=5, material="fabric",
      color="orange"),
    # Street furniture.
    k("fence", (2.0, 0.1, 1.0), "fence", STREET, "picket fence, railing, fencing, paling, palisade", cat=S,
      mass=25, material="wood", color="white"),
    k("gate", (1.2, 0.1, 1.2), "fence", STREET, "garden gate, wicket", cat=S, mass=20, material="wood",
      color="wood"),
    k("wall", (2.0, 0.3, 1.2), "garden_wall", STREET, "garden wall, stone wall, brick wall, low wall", cat=S,
      mass=1500, material="brick", color="brick"),
    k("lantern", (0.35, 0.35, 2.4), "post_lamp", STREET, "garden lantern, lantern post, park lamp, lamp standard",
      cat=S, mass=40, material="iron", color="black"),
    k("street lamp", (0.5, 0.5, 4.5), "post_lamp", STREET, "streetlight, street light, lamppost, lamp post,"
      " street lantern, streetlamp, light pole", cat=S, mass=150, material="steel", color="dark metal",
      p={"head": 0.12, "post": 0.08}),
    k("traffic light", (0.35, 0.35, 3.5), "traffic_light", STREET, "traffic signal, stoplight, stop light,"
      " traffic lights", cat=S, mass=100, material="steel", color="dark metal"),
    k("sign", (0.6, 0.05, 2.2), "sign", STREET, "road sign, street sign, signpost, stop sign, traffic sign",
      cat=S, mass=15, material="aluminium", color="red"),
    k("mailbox", (0.25, 0.45, 1.2), "mailbox", STREET, "letterbox, letter box, postbox, post box, mail box",
      cat=S, mass=15, material="steel", color="blue"),
    k("hydrant", (0.4, 0.3, 0.75), "hydrant", STREET, "fire hydrant, fireplug, fire plug", cat=S, mass=80,
      material="iron", color="red"),
    k("bollard", (0.2, 0.2, 0.9), "lathe_solid", STREET, "post, pillar, stanchion, column", cat=S, mass=30,
      material="steel", color="dark metal", p={"radii": ((1, 0), (1, 1)), "cap": 0.06, "cap_color": "silver"}),
    k("traffic cone", (0.36, 0.36, 0.7), "lathe_solid", STREET, "cone, pylon, safety cone, road cone", cat=S,
      mass=3, material="rubber", color="orange", p={"radii": ((1, 0), (1, 0.04), (0.55, 0.06), (0.12, 1))}),
    k("fountain", (2.0, 2.0, 1.5), "fountain", STREET, "water fountain, drinking fountain, well", cat=S,
      mass=3000, material="stone", color="stone"),
    k("monument", (1.0, 1.0, 3.0), "statue", STREET, "memorial, large statue, obelisk", cat=S, mass=3000,
      material="stone", color="stone", p={"plinth": 0.3}),
    # Garden and camp.
    k("fire pit", (0.9, 0.9, 0.45), "fire_pit", MAKER, "firepit, fire bowl, fire ring, brazier", cat=G, mass=80,
      material="stone", color="stone"),
    k("campfire", (0.8, 0.8, 0.6), "fire_pit", MAKER, "bonfire, camp fire, fire, open fire", cat=G, mass=15,
      material="wood", color="bark", p={"ring_": False}),
    k("stone", (0.25, 0.2, 0.14), "rock", "field stone typical (Wentworth cobble class)", "rock, pebble, cobble,"
      " cobblestone", cat=G, mass=9, material="stone", color="stone"),
    k("boulder", (1.2, 1.0, 0.8), "rock", "Wentworth boulder class (> 0.256 m)", "big rock, large stone", cat=G,
      mass=1300, material="stone", color="stone"),
    k("log", (1.0, 0.3, 0.3), "log", MAKER, "tree trunk, firewood, timber log, woodpile", cat=G, mass=40,
      material="wood", color="bark"),
    k("stump", (0.5, 0.5, 0.4), "lathe_solid", NURSERY, "tree stump, stub", cat=G, mass=50, material="wood",
      color="bark", p={"radii": ((1.15, 0), (1, 0.12), (1, 1))}),
    k("parasol", (2.5, 2.5, 2.4), "parasol", MAKER, "umbrella, sunshade, patio umbrella, beach umbrella", cat=G,
      mass=12, material="fabric", color="white"),
    k("grill", (0.6, 0.6, 1.0), "grill", MAKER, "barbecue, bbq, barbeque, charcoal grill, kettle grill", cat=G,
      mass=15, material="iron", color="black"),
    k("ladder", (0.5, 0.7, 1.6), "ladder", MAKER, "step ladder, stepladder, steps", cat=G, mass=7,
      material="aluminium", color="silver"),
    k("birdbath", (0.5, 0.5, 0.8), "birdbath", MAKER, "bird bath, bird feeder", cat=G, mass=40, material="stone",
      color="stone"),
    k("gnome", (0.2, 0.18, 0.4), "gnome", MAKER, "garden gnome, dwarf, lawn gnome", cat=G, mass=2,
      material="ceramic", color="blue"),
    k("deck chair", (0.6, 1.2, 0.95), "deck_chair", MAKER, "sun lounger, lounger, deckchair, lawn chair,"
      " beach chair, garden chair, sunbed", cat=G, mass=8, material="wood", color="blue", surface=True,
      surface_height=0.4),
    k("tarp", (1.5, 1.0, 0.02), "flat", MAKER, "tarpaulin, groundsheet, canvas sheet, cover", cat=G, mass=2,
      material="fabric", color="blue", flat=True, p={"border": False}),
    k("hay bale", (1.2, 0.5, 0.4), "cushion", MAKER, "haystack, bale, bale of hay, straw bale", cat=G, mass=25,
      material="plant", color="khaki", surface=True, p={"roundness": 0.2}),
    k("pond", (2.0, 1.5, 0.05), "lathe_solid", MAKER, "pool, puddle, garden pond", cat=G, mass=50,
      material="stone", color="water", flat=True, surface=True, p={"radii": ((1, 0), (1, 1))}),
]
