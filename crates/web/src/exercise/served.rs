//! An exercise's answers made on the model's runs worker (`crate::worker::client::RunsWorker`),
//! not on the page: an answer may be a bump run (seconds on a stiff car) or a design map, and
//! the page then carries no nonlinear solver. The page sends the exercise's own link on its
//! case ([`asked`]); the worker reads it back as the page does ([`super::app::open`]) and answers
//! every question ([`ANSWERS`]) or the prediction's before and after ([`OUTCOME`]).

use qcar_sim::exercise::{Exercise, Outcome, Subject};

use super::ExercisePage;
use crate::worker::protocol::{decode, encode, solver_settings};

/// The job of every question's answer: a `Vec<Result<f64, String>>`, in question order.
pub const ANSWERS: &str = "answers";
/// The job of the prediction's before and after: a `Result<Outcome, String>`.
pub const OUTCOME: &str = "outcome";

/// What the worker is sent: the link of `exercise` on `case`.
pub fn asked<S: Subject>(exercise: &Exercise<S>, case: &S::Case) -> String {
    crate::page::link::query(&exercise.to_pairs(case))
}

/// Serves job `what` of `P`'s exercises, if it is one (`None`: not an exercise's).
pub fn serve<P: ExercisePage>(what: &str, input: &[u8]) -> Option<Result<Vec<u8>, String>> {
    let job = match what {
        ANSWERS => Job::Answers,
        OUTCOME => Job::Outcome,
        _ => return None,
    };
    Some(decode::<String>(input).and_then(|q| answer::<P>(job, &q)))
}

#[derive(Clone, Copy)]
enum Job {
    Answers,
    Outcome,
}

fn answer<P: ExercisePage>(job: Job, query: &str) -> Result<Vec<u8>, String> {
    let opened = super::app::open::<P>(query);
    let ex = opened.exercise.ok_or("the exercise's link has no questions")?;
    let case = P::case(&opened.page.model);
    let settings = solver_settings();
    match job {
        Job::Answers => encode(&ex.answers(&case, &settings)),
        Job::Outcome => {
            let p = ex.predict.ok_or("the exercise has no prediction")?;
            encode::<Result<Outcome, String>>(&p.outcome(&case, &settings))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::full_car::FullCarPage;

    fn served<T: serde::de::DeserializeOwned>(what: &str, query: &str) -> T {
        let input = encode(&query.to_string()).expect("encodes");
        let bytes = crate::models::full_car::RUNS_SERVE(what, &input, &mut |_| {}).expect("served");
        decode(&bytes).expect("decodes")
    }

    #[test]
    fn the_worker_answers_as_the_page_would_for_the_car_handed_out() {
        // A hidden value travels in the link's blob: the worker reads it back as the page does.
        let link = "model=full-car&exercise=1&q1=peak-roll&q2=roll-hz&q3=warp-stiffness&predict=rms-roll&change=arb-front:20000&arb-rear=15000&side=left&ix=900";
        let opened = super::super::app::open::<FullCarPage>(link);
        // The page's own link for its exercise on its car, Ix hidden (in the blob).
        let mut ex = opened.exercise.expect("an exercise");
        ex.hidden = vec!["ix"];
        let case = <FullCarPage as ExercisePage>::case(&opened.page.model);
        let query = asked(&ex, &case);
        assert!(!query.contains("ix=900") && query.contains("hidden="), "{query}");
        let settings = solver_settings();
        let answers: Vec<Result<f64, String>> = served(ANSWERS, &query);
        assert_eq!(answers, ex.answers(&case, &settings));
        assert!(answers.iter().all(Result::is_ok) && answers.len() == 3);
        let outcome: Result<Outcome, String> = served(OUTCOME, &query);
        assert_eq!(outcome, ex.predict.expect("a prediction").outcome(&case, &settings));
        // A link with no question is named; a job that is not an exercise's goes on to the runs.
        let none = crate::models::full_car::RUNS_SERVE(
            ANSWERS,
            &encode(&"model=full-car".to_string()).expect("encodes"),
            &mut |_| {},
        );
        assert!(none.is_err_and(|e| e.contains("no questions")));
        assert!(serve::<FullCarPage>("bump", &[]).is_none());
    }
}
