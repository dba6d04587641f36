"""The Santa Fe ant as a PonyGE2 fitness function (our code, run by PonyGE2 as the baseline of
bench/parts/ponyge2.js): the phenotype is split into tokens, built into a tree and the tree is
walked again and again until the step budget is spent or the food is gone, as GE libraries
usually run the ant. move, left and right cost one step; food-ahead? none; a pass with no
action idles one step. The same rules as bench/baselines/santa-fe-tree.js, so it eats exactly
the food the product's simulator counts (checked by the bench before it times anything)."""

DIRS = [(1, 0), (0, -1), (-1, 0), (0, 1)]  # east, north (y grows downwards), west, south


def parse_ant(text):
    tokens = text.split()
    at = 0

    def expect(token):
        nonlocal at
        if at >= len(tokens) or tokens[at] != token:
            raise ValueError("expected %r at token %d" % (token, at + 1))
        at += 1

    def block(closing):
        nonlocal at
        nodes = []
        while at < len(tokens) and tokens[at] != closing:
            token = tokens[at]
            at += 1
            if token in ("move", "left", "right"):
                nodes.append(token)
            elif token == "ifelse":
                expect("food-ahead?")
                expect("[")
                then = block("]")
                expect("]")
                expect("[")
                otherwise = block("]")
                expect("]")
                nodes.append((then, otherwise))
            else:
                raise ValueError("unknown token %r at token %d" % (token, at))
        return nodes

    return block(None)


class Trail:
    def __init__(self, arena):
        self.width = arena["width"]
        self.height = arena["height"]
        self.food = [1 if ch == "F" else 0 for row in arena["grid"] for ch in row]
        self.total = sum(self.food)
        start = arena["start"][0]
        self.start = (start["x"], start["y"], (round(start["heading"] / 90) % 4 + 4) % 4)

    def run(self, program, steps):
        food = list(self.food)
        width, height, total = self.width, self.height, self.total
        state = {"x": self.start[0], "y": self.start[1], "dir": self.start[2], "used": 0, "eaten": 0}

        def ahead():
            dx, dy = DIRS[state["dir"]]
            return ((state["y"] + dy) % height) * width + (state["x"] + dx) % width

        def done():
            return state["used"] >= steps or state["eaten"] == total

        def walk(nodes):
            for node in nodes:
                if done():
                    return
                if node == "move":
                    cell = ahead()
                    state["x"], state["y"] = cell % width, cell // width
                    if food[cell] == 1:
                        food[cell] = 0
                        state["eaten"] += 1
                    state["used"] += 1
                elif node == "left":
                    state["dir"] = (state["dir"] + 1) % 4
                    state["used"] += 1
                elif node == "right":
                    state["dir"] = (state["dir"] + 3) % 4
                    state["used"] += 1
                else:
                    walk(node[0] if food[ahead()] == 1 else node[1])

        while not done():
            before = state["used"]
            walk(program)
            if state["used"] == before:
                state["used"] += 1
        return state["eaten"]


def make_fitness(base_ff, trail, steps):
    """A PonyGE2 fitness class (subclass of its base_ff) that counts its evaluations."""

    class santa_fe_ant(base_ff):
        maximise = True
        default_fitness = 0

        def __init__(self):
            super().__init__()
            self.evaluations = 0

        def evaluate(self, ind, **kwargs):
            self.evaluations += 1
            return trail.run(parse_ant(ind.phenotype), steps)

    return santa_fe_ant()
