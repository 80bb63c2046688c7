//! Value parsers for the options that accept a leading `-` (so that `-1`
//! or `-1e-6` reaches the range check and its message instead of being read
//! as a flag): a value that is itself a long flag means the option was
//! given none, and is refused naming both.

use std::ffi::OsString;

use clap::builder::{StringValueParser, TypedValueParser};

/// `Err` if `value` is a long flag (`--name`), the next option.
fn not_a_flag(value: &str) -> Result<(), String> {
    let is_flag = value
        .strip_prefix("--")
        .and_then(|rest| rest.chars().next())
        .is_some_and(|c| c.is_ascii_alphabetic());
    if is_flag {
        Err(format!(
            "no value given (the next argument is the option {value})"
        ))
    } else {
        Ok(())
    }
}

/// A number (`f64`'s own spelling, `inf` and `nan` included).
pub fn number() -> impl TypedValueParser<Value = f64> {
    StringValueParser::new().try_map(|s| {
        not_a_flag(&s)?;
        s.trim().parse::<f64>().map_err(|e| e.to_string())
    })
}

/// Text read later (a quantity with a unit, a range, a point).
pub fn text() -> impl TypedValueParser<Value = String> {
    StringValueParser::new().try_map(|s| not_a_flag(&s).map(|()| s))
}

/// Where a command line failed to parse, the first option of `command`'s
/// subcommand that takes a value but is directly followed by another
/// option (`--gamma --rs 1e-6`): clap reports only the stray value that
/// follows (`1e-6`), which does not name the option that lost it.
pub fn option_without_value(command: &clap::Command, args: &[OsString]) -> Option<String> {
    let args: Vec<&str> = args.iter().skip(1).filter_map(|a| a.to_str()).collect();
    let sub = command.find_subcommand(args.first()?)?;
    args.windows(2).find_map(|pair| {
        let name = pair[0].strip_prefix("--")?;
        let takes_value = sub
            .get_arguments()
            .any(|a| a.get_long() == Some(name) && a.get_action().takes_values());
        (takes_value && not_a_flag(pair[1]).is_err()).then(|| {
            format!(
                "error: --{name}: no value given (the next argument is the option {})",
                pair[1]
            )
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_option_followed_by_an_option_is_named() {
        let command = clap::Command::new("t").subcommand(
            clap::Command::new("run")
                .arg(clap::Arg::new("gamma").long("gamma"))
                .arg(clap::Arg::new("rs").long("rs"))
                .arg(
                    clap::Arg::new("json")
                        .long("json")
                        .action(clap::ArgAction::SetTrue),
                ),
        );
        let args = |line: &str| line.split(' ').map(OsString::from).collect::<Vec<_>>();
        let message = option_without_value(&command, &args("t run --gamma --rs 1e-6")).unwrap();
        assert!(
            message.contains("--gamma") && message.contains("--rs"),
            "{message}"
        );
        assert_eq!(
            option_without_value(&command, &args("t run --json --rs 1e-6")),
            None
        );
        assert_eq!(
            option_without_value(&command, &args("t run --gamma 1 --rs 2")),
            None
        );
    }

    #[test]
    fn a_long_flag_is_no_value_but_a_negative_number_is_one() {
        assert!(not_a_flag("--rs").is_err());
        for value in ["-1", "-1e-6", "-inf", "--", "-", "--5", "340 ± 20"] {
            assert!(not_a_flag(value).is_ok(), "{value}");
        }
    }
}
