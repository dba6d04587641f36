"""Runs PonyGE2's own search loop on the Santa Fe ant for bench/parts/ponyge2.js and prints one
JSON line: evaluations, CPU seconds of the search, best food. Usage:
  python run_santa_fe.py <PonyGE2 checkout> <job.json>     (job: arena, steps, population, generations, seed, grammar)
  python run_santa_fe.py <PonyGE2 checkout> <job.json> --check   (food of job["programs"], no search)"""
import json
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    checkout, job_file = sys.argv[1], sys.argv[2]
    with open(job_file) as f:
        job = json.load(f)
    sys.path.insert(0, HERE)
    from santa_fe_ant import Trail, parse_ant, make_fitness
    trail = Trail(job["arena"])
    if "--check" in sys.argv:
        print(json.dumps([trail.run(parse_ant(p), job["steps"]) for p in job["programs"]]))
        return
    src = os.path.join(checkout, "src")
    sys.path.insert(0, src)
    os.chdir(src)  # PonyGE2 finds its files relative to src/
    from algorithm.parameters import params, set_params
    from fitness.base_ff_classes.base_ff import base_ff
    fitness = make_fitness(base_ff, trail, job["steps"])
    params["FITNESS_FUNCTION"] = fitness  # already callable: PonyGE2 imports no fitness module
    set_params([
        "--grammar_file", job["grammar"],
        "--population_size", str(job["population"]),
        "--generations", str(job["generations"]),
        "--random_seed", str(job["seed"]),
        "--max_wraps", "10",
        "--codon_size", "256",
        "--crossover_probability", "0.9",
        "--mutation_probability", "0.01",
        "--debug", "--silent",
    ], create_files=False)
    params["SAVE_PLOTS"] = False
    started = time.process_time()
    individuals = params["SEARCH_LOOP"]()
    seconds = time.process_time() - started
    best = max(ind.fitness for ind in individuals if not ind.invalid)
    print(json.dumps({"evaluations": fitness.evaluations, "seconds": seconds, "best": best}))


if __name__ == "__main__":
    main()
